// gv-testgen ball CX CY CZ RADIUS VOXEL OUT.vdb: an occupancy volume holding one solid ball (1 inside, 0
// outside) wherever and however fine it is asked for: a hull that fits no capture, for gv-photohull.
#include "tests/testgen/testgen.h"

#include "formats/voxel_volume.h"
#include "libshared/error.h"

#include <cmath>
#include <cstdlib>

namespace {

int ball(const std::vector<std::string>& args) {
  if (args.size() != 6) throw gv::UsageError("ball CX CY CZ RADIUS VOXEL OUT.vdb");
  double v[5];
  for (int i = 0; i < 5; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(args[static_cast<std::size_t>(i)].c_str(), &end);
    if (*end != '\0' || !std::isfinite(v[i])) throw gv::UsageError("ball: '" + args[static_cast<std::size_t>(i)] + "' is not a number");
  }
  const Eigen::Vector3d centre(v[0], v[1], v[2]);
  const double radius = v[3], voxel = v[4];
  if (!(radius > 0) || !(voxel > 0) || radius / voxel > 500) throw gv::UsageError("ball: RADIUS and VOXEL must be positive, RADIUS/VOXEL <= 500");
  gv::VoxelGrid grid;
  grid.voxel = voxel;
  const int n = 2 * static_cast<int>(std::ceil(radius / voxel)) + 3;
  grid.dims = Eigen::Vector3i::Constant(n);
  grid.origin = centre - voxel * Eigen::Vector3d::Constant((n - 1) / 2.0);
  grid.value.assign(static_cast<std::size_t>(n) * n * n, 0.0f);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        if ((grid.centre(x, y, z) - centre).norm() <= radius) grid.value[grid.index(x, y, z)] = 1;
  gv::write_volume(gv::volume_from_grid(grid), args[5]);
  return 0;
}

GV_TESTGEN("ball", "CX CY CZ RADIUS VOXEL OUT.vdb", ball);

} // namespace
