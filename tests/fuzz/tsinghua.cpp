// A Tsinghua dome `calibParams*.txt` calibration through read_tsinghua_calib (gv-import).
#include "formats/calibration.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("tsinghua/calibParams.txt", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_tsinghua_calib(path); });
  return 0;
}
