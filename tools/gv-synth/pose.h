#pragma once
// A pose of the actor and the skin it gives: forward kinematics over the skeleton, then linear blend
// skinning of the rest mesh plus the hem's swing.
#include "tools/gv-synth/actor.h"

#include <Eigen/Geometry>

#include <vector>

namespace gv::synth {

struct Pose {
  // Per bone, its rotation about its own joint, in its parent's frame.
  std::vector<Eigen::Matrix3d> rotation = std::vector<Eigen::Matrix3d>(kBoneCount, Eigen::Matrix3d::Identity());
  Eigen::Vector3d root = Eigen::Vector3d::Zero(); // world position of the pelvis joint
  double heading = 0;                             // radians about +z; 0 faces +x
  Eigen::Vector3d hem = Eigen::Vector3d::Zero();  // world offset of the hem's edge from where the body puts it
};

// Per bone, the rigid motion that takes rest-pose points of that bone to the world.
std::vector<Eigen::Affine3d> bone_transforms(const Actor& actor, const Pose& pose);

// The posed skin: positions, vertex normals and colours; the "material" property is carried over.
Mesh pose_mesh(const Actor& actor, const Pose& pose);

} // namespace gv::synth
