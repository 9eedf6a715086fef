#pragma once
// The player's cameras as OpenGL matrices, with no OpenGL: a capture camera exactly (K, R, t and image
// size, distortion ignored), and the free orbit camera of the mouse. The player's world is z up with
// the floor at z = 0 (DESIGN.md §3); a rig in another frame is brought into it by world_from_rig.
#include "libshared/camera.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gv {

struct ViewMatrices {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();       // world → GL eye (x right, y up, −z forward)
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity(); // eye → clip
};

// OpenCV's x_cam = R·X + t with y down and z forward becomes GL's eye space by flipping y and z; the
// projection maps pixel u (centre of column u at u) to NDC 2(u + 0.5)/w − 1 and row v (from the top) to
// 1 − 2(v + 0.5)/h, so a render through it lines up with the camera's image pixel for pixel.
ViewMatrices camera_view(const Camera& camera, double near, double far);

// The rig's coordinates (and a character reconstructed in them) → the player's world: the shortest
// rotation that takes `up` to +z, then the floor {X : up·X = floor} down to z = 0. The identity for a
// rig that is z up with its floor at 0, as everything gv makes.
Eigen::Isometry3d world_from_rig(const Eigen::Vector3d& up, double floor);

struct Orbit {
  Eigen::Vector3d target{0, 0, 1};
  double azimuth = -1.2;  // radians about z, from +x
  double elevation = 0.25; // radians above the floor plane
  double distance = 5;
  double fov_y = 0.7;     // radians
};
ViewMatrices orbit_view(const Orbit& orbit, int width, int height, double near, double far);

} // namespace gv
