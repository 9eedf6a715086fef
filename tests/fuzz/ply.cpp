// A PLY mesh through read_mesh.
#include "tests/fuzz/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gv::fuzz::read_mesh_file("mesh.ply", data, size);
  return 0;
}
