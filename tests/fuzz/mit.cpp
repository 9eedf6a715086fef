// The MIT set's calibration folder through read_mit_calibration (gv-import): the input is
// Camera1.Pmat.cal, a 3×4 projection matrix decomposed into K, R and t.
#include "formats/calibration.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("mit/calibration/Camera1.Pmat.cal", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_mit_calibration(std::filesystem::path(path).parent_path().string()); });
  return 0;
}
