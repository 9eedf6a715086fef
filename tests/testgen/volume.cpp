// gv-testgen volume KIND OUT.vdb: small volumes for the tools that read .vdb files, a ball of radius
// 12 voxels (1 cm) centred at (0, 0, 1):
//   ball          the occupancy grid alone, as gv-hull writes it
//   colour-ball   occupancy and a colour grid on the same voxels, as gv-photohull writes it
//   no-occupancy  one float grid named "density", which no gv stage writes
#include "tests/testgen/testgen.h"

#include "formats/volume.h"
#include "libshared/error.h"

namespace gv::testgen {
namespace {

int run(const std::vector<std::string>& args) {
  if (args.size() != 2) throw gv::UsageError("usage: gv-testgen volume KIND OUT.vdb");
  const std::string& kind = args[0];
  openvdb::initialize();
  gv::Volume volume;
  auto transform = gv::volume_transform(0.01, Eigen::Vector3d(0, 0, 1));
  if (kind != "ball" && kind != "colour-ball" && kind != "no-occupancy")
    throw gv::UsageError("unknown volume kind '" + kind + "'");
  auto occupancy = openvdb::FloatGrid::create(0.0f);
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j)
      for (int k = -12; k <= 12; ++k)
        if (i * i + j * j + k * k <= 144) occupancy->tree().setValue(openvdb::Coord(i, j, k), 1.0f);
  occupancy->setName(kind == "no-occupancy" ? "density" : "occupancy");
  occupancy->setTransform(transform);
  volume.occupancy = occupancy;
  if (kind == "colour-ball") {
    volume.colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
    volume.colour->setName("colour");
    volume.colour->setTransform(transform);
    for (auto it = occupancy->cbeginValueOn(); it; ++it) {
      const openvdb::Coord c = it.getCoord();
      volume.colour->tree().setValue(c, openvdb::Vec3s((c.x() + 12) / 24.0f, (c.y() + 12) / 24.0f, (c.z() + 12) / 24.0f));
    }
  }
  if (kind == "no-occupancy") {
    // gv's writer insists on an occupancy grid; this file is the one it would refuse.
    openvdb::io::File file(args[1]);
    file.write({occupancy});
    file.close();
    return 0;
  }
  gv::write_volume(volume, args[1]);
  return 0;
}

} // namespace
} // namespace gv::testgen

GV_TESTGEN("volume", "ball|colour-ball|no-occupancy OUT.vdb", gv::testgen::run);
