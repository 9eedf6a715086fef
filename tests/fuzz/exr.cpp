// An OpenEXR geometry image through read_geometry_image.
#include "formats/geometry_image.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("image.exr", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_geometry_image(path); });
  return 0;
}
