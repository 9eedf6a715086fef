// cameras.yaml (OpenCV FileStorage YAML) through read_rig.
#include "formats/rig.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("cameras.yaml", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_rig(path); });
  return 0;
}
