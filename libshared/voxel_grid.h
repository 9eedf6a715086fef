#pragma once
// A dense block of voxels: value[(z·dims.y + y)·dims.x + x] for voxel (x, y, z), centred at
// origin + voxel·(x, y, z). gv-hull and gv-photohull carve into one (occupancy in [0, 1]: 0 outside,
// 1 inside, the fraction of the voxel's samples kept on the surface); gv-mc meshes one. On disk it is an
// OpenVDB grid (formats/volume.h), which stores only what is not background.
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace gv {

struct VoxelGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double voxel = 0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  std::vector<float> value;

  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims.y() + y) * dims.x() + x;
  }
  Eigen::Vector3d centre(int x, int y, int z) const { return origin + voxel * Eigen::Vector3d(x, y, z); }
  // Voxels with value >= 0.5.
  long occupied() const {
    long n = 0;
    for (float v : value) n += v >= 0.5f;
    return n;
  }
};

} // namespace gv
