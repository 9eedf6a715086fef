// An AVI geometry video through read_geometry_video_header (gv-info) and GeometryVideoReader, every frame.
#include "formats/geometry_video.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gv::fuzz::write("video.avi", data, size);
  gv::fuzz::read_or_refuse([&] { gv::read_geometry_video_header(path); });
  gv::fuzz::read_or_refuse([&] {
    gv::GeometryVideoReader reader(path);
    gv::GeometryImage image;
    while (reader.read(image)) {
    }
  });
  return 0;
}
