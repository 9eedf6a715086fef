#include "libshared/root_placement.h"

#include <algorithm>

namespace gv {

Eigen::Isometry3d floor_pose(const RootPose& r) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(Eigen::Vector3d(r.position.x(), r.position.y(), 0));
  p.rotate(Eigen::AngleAxisd(r.heading, Eigen::Vector3d::UnitZ()));
  return p;
}

Eigen::Isometry3d step_after(const std::vector<RootPose>& root, int f) {
  if (root.size() < 2) return Eigen::Isometry3d::Identity();
  const auto a = static_cast<std::size_t>(std::min(f, static_cast<int>(root.size()) - 2));
  return floor_pose(root[a]).inverse() * floor_pose(root[a + 1]);
}

} // namespace gv
