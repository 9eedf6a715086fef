// A Middlebury `*_par.txt` calibration through read_middlebury_par (gv-import).
#include "formats/calibration.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("middlebury/temple_par.txt", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_middlebury_par(path); });
  return 0;
}
