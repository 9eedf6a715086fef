#pragma once
// The ground the motion stages measure on: the rig's floor plane and up axis (cameras.yaml `up`,
// `floor`) turned into a frame whose z is the height above the floor and whose x, y lie on it. It is the
// rotation gv-play's world_from_rig uses, so headings measured here are the headings the player turns by.
#include <Eigen/Core>

namespace gv {

struct FloorFrame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); // rig direction → floor-frame direction
  double floor = 0;                                       // up·X of the floor

  // For a rig whose floor is {X : up·X = floor}; `up` need not be unit length.
  static FloorFrame from_rig(const Eigen::Vector3d& up, double floor);
  // Rig position → (ground x, ground y, height above the floor), and back.
  Eigen::Vector3d to_floor(const Eigen::Vector3d& rig) const;
  Eigen::Vector3d to_rig(const Eigen::Vector3d& floor_point) const;
};

} // namespace gv
