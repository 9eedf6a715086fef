#pragma once
// Volumes on disk: OpenVDB .vdb files. gv-hull writes an occupancy FloatGrid named "occupancy" (1 inside
// the visual hull, 0 outside); gv-photohull adds a Vec3s grid named "colour" (linear RGB, 0..1) on the
// same voxels. The grid transform is the voxel size and the world placement: a uniform linear transform
// whose index point (i, j, k) is the *centre* of voxel (i, j, k), at origin + voxel_size·(i, j, k) in
// metres (OpenVDB's own convention, so that vdb_view, Houdini and Blender place it the same). The file
// carries the provenance as the file metadata "gv:provenance". This is the one gv header that includes
// OpenVDB; it compiles slowly, so include it only where a volume is read or written.
#include <openvdb/openvdb.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gv {

struct Volume {
  openvdb::FloatGrid::Ptr occupancy; // required, named "occupancy"
  openvdb::Vec3SGrid::Ptr colour;    // optional (null when absent), named "colour", same transform
};

// A grid transform with cubic voxels of `voxel_size` whose voxel (0, 0, 0) is centred at `origin`.
openvdb::math::Transform::Ptr volume_transform(double voxel_size, const Eigen::Vector3d& origin);

// Which grids read_volume reads: both, or the occupancy alone (a mesher needs no colour; reading the
// colour grid costs more than the occupancy).
enum class VolumeGrids { all, occupancy };

// Reads the "occupancy" grid and, when present and asked for, the "colour" grid. A missing, empty,
// truncated or not-VDB file, no occupancy FloatGrid, non-uniform voxels or a colour grid on other voxels
// throw gv::Error(path, reason).
Volume read_volume(const std::string& path, VolumeGrids grids = VolumeGrids::all);

// Writes atomically, Blosc- or zip-compressed as OpenVDB does by default. OpenVDB stamps each file with
// a random UUID; it is replaced by one derived from the file's other bytes, so the same volume gives the
// same bytes.
void write_volume(const Volume& volume, const std::string& path);

// What gv-info says of each grid in a .vdb file, without assuming gv wrote it.
struct GridSummary {
  std::string name, type;
  Eigen::Vector3d voxel_size = Eigen::Vector3d::Zero();
  long long active_voxels = 0;
  bool empty = true;                                    // no active voxel: the bounds are meaningless
  Eigen::Vector3d world_min = Eigen::Vector3d::Zero();  // outer faces of the active voxels' bounding box
  Eigen::Vector3d world_max = Eigen::Vector3d::Zero();
};
struct VolumeSummary {
  std::vector<GridSummary> grids;
  std::string provenance; // "gv:provenance", empty when absent
};
VolumeSummary summarize_volume(const std::string& path);

} // namespace gv
