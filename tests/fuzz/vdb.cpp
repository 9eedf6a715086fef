// An OpenVDB volume through read_volume (every stage after gv-hull) and summarize_volume (gv-info).
#include "formats/volume.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("volume.vdb", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_volume(path); });
  gv::fuzz::read_or_refuse([&] { gv::read_volume(path, gv::VolumeGrids::occupancy); });
  gv::fuzz::read_or_refuse([&] { gv::summarize_volume(path); });
  return 0;
}
