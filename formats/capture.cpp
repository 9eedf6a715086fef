#include "formats/capture.h"

#include "libshared/error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace fs = std::filesystem;

namespace gv {
namespace {

std::vector<unsigned char> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), std::string("cannot open: ") + std::strerror(errno));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path.string(), "cannot read");
  if (bytes.empty()) throw Error(path.string(), "empty file");
  return bytes;
}

bool is_png(const std::vector<unsigned char>& bytes) {
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::memcmp(bytes.data(), signature, 8) == 0;
}

cv::Mat read_png(const fs::path& path, int flags) {
  const std::vector<unsigned char> bytes = read_bytes(path);
  if (!is_png(bytes)) throw Error(path.string(), "not a PNG file");
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, flags);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) throw Error(path.string(), "corrupt or truncated PNG");
  return image;
}

void check_size(const cv::Mat& image, const Camera& camera, const fs::path& path) {
  if (image.cols != camera.width || image.rows != camera.height)
    throw Error(path.string(), "image is " + std::to_string(image.cols) + "×" + std::to_string(image.rows) +
                                   ", camera " + camera.name + " is " + std::to_string(camera.width) + "×" +
                                   std::to_string(camera.height));
}

} // namespace

Capture::Capture(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) throw Error(dir_.string(), "not a capture folder");
  rig_ = read_rig((dir_ / "cameras.yaml").string());
}

std::vector<std::string> Capture::motions() const {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    if (!entry.is_directory(ec) || entry.path().filename().string().starts_with(".")) continue;
    for (const Camera& c : rig_.cameras)
      if (fs::is_directory(entry.path() / c.name, ec)) {
        found.push_back(entry.path().filename().string());
        break;
      }
  }
  std::sort(found.begin(), found.end());
  return found;
}

int Capture::frame_count(const std::string& motion) const {
  const fs::path folder = dir_ / motion / rig_.cameras.at(0).name;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder.string(), "no frames of camera " + rig_.cameras[0].name);
  int count = 0;
  while (fs::exists(folder / (frame_name(count) + ".png"), ec)) ++count;
  if (count == 0) throw Error(folder.string(), "no frame " + frame_name(0) + ".png");
  return count;
}

fs::path Capture::image_path(const std::string& motion, int camera, int frame) const {
  return dir_ / motion / rig_.cameras.at(camera).name / (frame_name(frame) + ".png");
}

fs::path Capture::mask_path(const std::string& motion, int camera, int frame) const {
  return dir_ / motion / "mask" / rig_.cameras.at(camera).name / (frame_name(frame) + ".png");
}

cv::Mat Capture::image(const std::string& motion, int camera, int frame) const {
  const fs::path path = image_path(motion, camera, frame);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string(), "no such frame");
  cv::Mat image = read_png(path, cv::IMREAD_COLOR);
  check_size(image, rig_.cameras[camera], path);
  return image;
}

cv::Mat Capture::mask(const std::string& motion, int camera, int frame) const {
  const fs::path path = mask_path(motion, camera, frame);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string(), "no such mask");
  cv::Mat mask = read_png(path, cv::IMREAD_GRAYSCALE);
  check_size(mask, rig_.cameras[camera], path);
  cv::threshold(mask, mask, 127, 255, cv::THRESH_BINARY);
  return mask;
}

std::string Capture::frame_name(int frame) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d", frame);
  return name;
}

} // namespace gv
