#include "libshared/floor_frame.h"

#include <Eigen/Geometry>

namespace gv {

FloorFrame FloorFrame::from_rig(const Eigen::Vector3d& up, double floor) {
  FloorFrame f;
  f.rotation = Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.floor = floor;
  return f;
}

Eigen::Vector3d FloorFrame::to_floor(const Eigen::Vector3d& rig) const {
  return rotation * rig - Eigen::Vector3d(0, 0, floor);
}

Eigen::Vector3d FloorFrame::to_rig(const Eigen::Vector3d& floor_point) const {
  return rotation.transpose() * (floor_point + Eigen::Vector3d(0, 0, floor));
}

} // namespace gv
