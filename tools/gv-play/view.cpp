#include "tools/gv-play/view.h"

#include <Eigen/Geometry>

#include <cmath>

namespace gv {

namespace {

Eigen::Matrix4d depth_rows(Eigen::Matrix4d p, double near, double far) {
  p.row(2) << 0, 0, -(far + near) / (far - near), -2 * far * near / (far - near);
  p.row(3) << 0, 0, -1, 0;
  return p;
}

} // namespace

ViewMatrices camera_view(const Camera& camera, double near, double far) {
  ViewMatrices v;
  Eigen::Matrix4d cv = Eigen::Matrix4d::Identity();
  cv.topLeftCorner<3, 3>() = camera.R;
  cv.topRightCorner<3, 1>() = camera.t;
  v.view = Eigen::Vector4d(1, -1, -1, 1).asDiagonal() * cv;

  // In eye space X = x, Y = −y, Z = −z with the camera's (X, Y, Z); clip w = Z.
  const Eigen::Matrix3d& K = camera.K;
  double w = camera.width, h = camera.height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p.row(0) << 2 * K(0, 0) / w, -2 * K(0, 1) / w, -(2 * (K(0, 2) + 0.5) / w - 1), 0;
  p.row(1) << 0, 2 * K(1, 1) / h, -(1 - 2 * (K(1, 2) + 0.5) / h), 0;
  v.projection = depth_rows(p, near, far);
  return v;
}

Eigen::Isometry3d world_from_rig(const Eigen::Vector3d& up, double floor) {
  Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
  w.linear() = Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w.translation() = Eigen::Vector3d(0, 0, -floor);
  return w;
}

ViewMatrices orbit_view(const Orbit& o, int width, int height, double near, double far) {
  Eigen::Vector3d forward(-std::cos(o.elevation) * std::cos(o.azimuth), -std::cos(o.elevation) * std::sin(o.azimuth),
                          -std::sin(o.elevation));
  Eigen::Vector3d eye = o.target - o.distance * forward;
  Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Vector3d up = right.cross(forward);
  ViewMatrices v;
  v.view.row(0) << right.transpose(), -right.dot(eye);
  v.view.row(1) << up.transpose(), -up.dot(eye);
  v.view.row(2) << -forward.transpose(), forward.dot(eye);
  double f = 1 / std::tan(o.fov_y / 2), aspect = static_cast<double>(width) / height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  v.projection = depth_rows(p, near, far);
  return v;
}

} // namespace gv
