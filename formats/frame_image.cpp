#include "formats/frame_image.h"
#include "formats/png.h"

#include "libshared/error.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <string>

namespace fs = std::filesystem;

namespace gv {
namespace {

using ReadFrameImage = int (*)(const char*, int*, int*, unsigned char**, char*, std::size_t);

// The module beside the running program: BIN/../lib/gv/, in the build tree as once installed.
ReadFrameImage module(const fs::path& frame) {
  static std::once_flag once;
  static ReadFrameImage read = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path path = exe.parent_path().parent_path() / "lib" / "gv" / "gv-frame-image.so";
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) {
      failure = std::string("cannot read frames other than PNG: ") + dlerror();
      return;
    }
    read = reinterpret_cast<ReadFrameImage>(dlsym(library, "gv_read_frame_image"));
    if (!read) failure = "cannot read frames other than PNG: " + path.string() + " has no gv_read_frame_image";
  });
  if (!read) throw Error(frame.string(), failure);
  return read;
}

} // namespace

const char* const frame_image_extensions[6] = {".jpg", ".jpeg", ".tif", ".tiff", ".dpx", ".exr"};

bool is_frame_image_extension(const fs::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* known : frame_image_extensions)
    if (e == known) return true;
  return false;
}

cv::Mat read_frame_image(const fs::path& path) {
  const ReadFrameImage read = module(path);
  int width = 0, height = 0;
  unsigned char* pixels = nullptr;
  char error[512] = "";
  if (read(path.c_str(), &width, &height, &pixels, error, sizeof error) != 0) {
    std::string reason = error;
    // OpenImageIO names the file itself; the line already does.
    if (auto at = reason.find(path.string()); at != std::string::npos) reason.erase(at, path.string().size());
    throw Error(path.string(), "cannot read: " + reason);
  }
  cv::Mat image(height, width, CV_8UC3);
  std::copy(pixels, pixels + static_cast<std::size_t>(width) * height * 3, image.data);
  std::free(pixels);
  return image;
}

cv::Mat read_image_file(const fs::path& path) {
  return is_frame_image_extension(path) ? read_frame_image(path) : read_png(path, PngChannels::bgr);
}

} // namespace gv
