#include "tools/gv-key/key_files.h"

#include "formats/capture.h"
#include "formats/frame_image.h"
#include "formats/png.h"
#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/parallel_for.h"

#include <filesystem>
#include <iostream>
#include <vector>

namespace fs = std::filesystem;

namespace gv::key {
namespace {

cv::Mat read_image(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path, "no such file");
  if (fs::is_directory(path, ec)) throw Error(path, "is a folder, not an image");
  return read_image_file(path);
}

void write_mask(const cv::Mat& mask, const fs::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  AtomicOutput out(path);
  if (!write_png(out.temp_path(), mask)) throw Error(path.string(), "cannot write");
  out.commit();
}

} // namespace

void key_image_file(const std::string& input, const std::string& output, const std::string& plate,
                    const KeyOptions& options) {
  cv::Mat plate_image = plate.empty() ? cv::Mat() : read_image(plate);
  write_mask(key(read_image(input), options, plate_image, input), output);
}

void key_capture_frame(const std::string& capture_path, const std::string& motion, int frame, const std::string& plate,
                       const KeyOptions& options) {
  Capture capture(capture_path);
  const auto& cameras = capture.rig().cameras;
  std::vector<std::string> errors(cameras.size());
  parallel_for(cameras.size(), [&](std::size_t c) {
    try {
      int camera = int(c);
      cv::Mat plate_image = plate.empty() ? cv::Mat() : capture.image(plate, camera, 0);
      cv::Mat image = capture.image(motion, camera, frame);
      std::string file = capture.image_path(motion, camera, frame).string();
      write_mask(key(image, options, plate_image, file), capture.mask_path(motion, camera, frame));
    } catch (const std::exception& e) {
      errors[c] = e.what();
    }
  });
  std::string last;
  for (const auto& e : errors)
    if (!e.empty()) {
      if (!last.empty()) std::cerr << tool_name() << ": " << last << "\n";
      last = e;
    }
  if (!last.empty()) throw Error("", last);
}

} // namespace gv::key
