#include "formats/voxel_volume.h"

#include <openvdb/tools/Dense.h>

namespace gv {

Volume volume_from_grid(const VoxelGrid& grid, const std::vector<Eigen::Vector3f>* colour) {
  Volume volume;
  auto transform = volume_transform(grid.voxel, grid.origin);
  const openvdb::CoordBBox bbox(openvdb::Coord(0), openvdb::Coord(grid.dims.x() - 1, grid.dims.y() - 1,
                                                                  grid.dims.z() - 1));
  // LayoutXYZ: x varies fastest, as in VoxelGrid.
  openvdb::tools::Dense<const float, openvdb::tools::LayoutXYZ> dense(bbox, grid.value.data());
  volume.occupancy = openvdb::FloatGrid::create(0.0f);
  openvdb::tools::copyFromDense(dense, *volume.occupancy, 0.0f);
  volume.occupancy->setName("occupancy");
  volume.occupancy->setTransform(transform);
  volume.occupancy->setGridClass(openvdb::GRID_FOG_VOLUME);
  if (colour) {
    volume.colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
    volume.colour->setName("colour");
    volume.colour->setTransform(transform);
    auto accessor = volume.colour->getAccessor();
    for (auto it = volume.occupancy->cbeginValueOn(); it; ++it) {
      openvdb::CoordBBox box;
      it.getBoundingBox(box);
      for (auto c = box.begin(); c; ++c) {
        const Eigen::Vector3f& rgb = (*colour)[grid.index((*c).x(), (*c).y(), (*c).z())];
        accessor.setValue(*c, openvdb::Vec3s(rgb.x(), rgb.y(), rgb.z()));
      }
    }
  }
  return volume;
}

VoxelGrid grid_from_volume(const Volume& volume, std::vector<Eigen::Vector3f>* colour) {
  VoxelGrid grid;
  openvdb::CoordBBox bbox = volume.occupancy->evalActiveVoxelBoundingBox();
  if (bbox.empty()) bbox = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(0));
  bbox.expand(1);
  const openvdb::Coord lo = bbox.min(), size = bbox.dim();
  grid.voxel = volume.occupancy->voxelSize()[0];
  openvdb::Vec3d origin = volume.occupancy->indexToWorld(lo);
  grid.origin = Eigen::Vector3d(origin.x(), origin.y(), origin.z());
  grid.dims = Eigen::Vector3i(size.x(), size.y(), size.z());
  grid.value.assign(static_cast<std::size_t>(size.x()) * size.y() * size.z(), 0.0f);
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, grid.value.data());
  openvdb::tools::copyToDense(*volume.occupancy, dense);
  if (colour) {
    colour->assign(grid.value.size(), Eigen::Vector3f::Zero());
    if (volume.colour) {
      auto accessor = volume.colour->getConstAccessor();
      for (int z = 0; z < size.z(); ++z)
        for (int y = 0; y < size.y(); ++y)
          for (int x = 0; x < size.x(); ++x) {
            openvdb::Vec3s v = accessor.getValue(lo + openvdb::Coord(x, y, z));
            (*colour)[grid.index(x, y, z)] = Eigen::Vector3f(v.x(), v.y(), v.z());
          }
    }
  }
  return grid;
}

} // namespace gv
