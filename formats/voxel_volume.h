#pragma once
// Between the dense VoxelGrid the stages compute on and the sparse OpenVDB volume they store.
#include "formats/volume.h"
#include "libshared/voxel_grid.h"

namespace gv {

// The occupancy grid of a VoxelGrid: its non-zero voxels become active values, the transform places
// voxel (0, 0, 0) at grid.origin. Colour (optional, #voxels RGB in 0..1) goes to the "colour" grid on
// the same active voxels.
Volume volume_from_grid(const VoxelGrid& grid, const std::vector<Eigen::Vector3f>* colour = nullptr);

// The occupancy of a volume as a dense block over its active voxels' bounds, one voxel larger on every
// side. `colour` (optional) receives the colour grid's values per voxel (zero where it has none).
VoxelGrid grid_from_volume(const Volume& volume, std::vector<Eigen::Vector3f>* colour = nullptr);

} // namespace gv
