// The module of formats/frame_image.h: the one place that links OpenImageIO. Its entry point is C, so
// that it is found with dlsym without C++ name mangling.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

float srgb_encode(float linear) {
  if (!(linear > 0)) return 0;
  if (linear >= 1) return 1;
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1 / 2.4f) - 0.055f;
}

void set_error(char* error, std::size_t size, const std::string& text) {
  std::snprintf(error, size, "%s", text.c_str());
}

} // namespace

// Reads PATH into a malloc'ed 8-bit BGR buffer of *width × *height pixels. Returns 0, or 1 with a
// reason (no newline) in `error`.
extern "C" int gv_read_frame_image(const char* path, int* width, int* height, unsigned char** bgr, char* error,
                                   std::size_t error_size) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    set_error(error, error_size, why.empty() ? "cannot read" : why);
    return 1;
  }
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1) {
    set_error(error, error_size, "not a 2-D image");
    return 1;
  }
  if (static_cast<double>(spec.width) * spec.height * spec.nchannels > 4e8) {
    set_error(error, error_size, "image of " + std::to_string(spec.width) + "×" + std::to_string(spec.height) + " is too large");
    return 1;
  }
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
  std::vector<float> values(pixels * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, values.data())) {
    std::string why = in->geterror();
    set_error(error, error_size, why.empty() ? "cannot read its pixels" : why);
    return 1;
  }
  const bool linear = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF ||
                      spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  *bgr = static_cast<unsigned char*>(std::malloc(pixels * 3));
  if (!*bgr) {
    set_error(error, error_size, "out of memory");
    return 1;
  }
  for (std::size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < 3; ++c) {
      // Grey frames give every channel the one value; RGB(A) frames their first three, reversed.
      float v = values[p * spec.nchannels + (spec.nchannels >= 3 ? 2 - c : 0)];
      if (linear) v = srgb_encode(v);
      v = std::isfinite(v) ? std::fmin(std::fmax(v, 0.0f), 1.0f) : 0.0f;
      (*bgr)[p * 3 + c] = static_cast<unsigned char>(std::lround(v * 255));
    }
  *width = spec.width;
  *height = spec.height;
  return 0;
}
