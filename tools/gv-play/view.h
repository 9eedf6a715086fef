#pragma once
// The player's cameras as OpenGL matrices, with no OpenGL: a capture camera exactly (K, R, t and image
// size, distortion ignored), and the free orbit camera of the mouse. World: z up (DESIGN.md §3).
#include "libshared/camera.h"

#include <Eigen/Core>

namespace gv {

struct ViewMatrices {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();       // world → GL eye (x right, y up, −z forward)
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity(); // eye → clip
};

// OpenCV's x_cam = R·X + t with y down and z forward becomes GL's eye space by flipping y and z; the
// projection maps pixel u (centre of column u at u) to NDC 2(u + 0.5)/w − 1 and row v (from the top) to
// 1 − 2(v + 0.5)/h, so a render through it lines up with the camera's image pixel for pixel.
ViewMatrices camera_view(const Camera& camera, double near, double far);

struct Orbit {
  Eigen::Vector3d target{0, 0, 1};
  double azimuth = -1.2;  // radians about z, from +x
  double elevation = 0.25; // radians above the floor plane
  double distance = 5;
  double fov_y = 0.7;     // radians
};
ViewMatrices orbit_view(const Orbit& orbit, int width, int height, double near, double far);

} // namespace gv
