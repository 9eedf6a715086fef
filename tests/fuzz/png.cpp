// A PNG image through read_png, as a colour frame and as a grey mask.
#include "formats/png.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("image.png", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_png(path, gv::PngChannels::bgr); });
  gv::fuzz::read_or_refuse([&] { gv::read_png(path, gv::PngChannels::grey); });
  return 0;
}
