// A motion graph's JSON through read_motion_graph.
#include "formats/motion_graph.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("character.json", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_motion_graph(path); });
  return 0;
}
