#pragma once
// One calibrated camera in OpenCV's model (DESIGN.md §3): x_cam = R·X_world + t, image x right, y down,
// z forward; pixel = K · distort(x_cam / z_cam) with dist = (k1 k2 p1 p2 k3). Pixel centres are at
// integer coordinates, (0,0) the centre of the top-left pixel.
#include <Eigen/Core>

#include <string>

namespace gv {

struct Camera {
  std::string name;
  int width = 0, height = 0;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 5, 1> dist = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  // Camera centre in world coordinates: −Rᵀt.
  Eigen::Vector3d centre() const;
  // R·X + t.
  Eigen::Vector3d to_camera(const Eigen::Vector3d& X) const;
  // Pixel of a world point (with distortion). Meaningless when to_camera(X).z() <= 0: check in_front.
  Eigen::Vector2d project(const Eigen::Vector3d& X) const;
  bool in_front(const Eigen::Vector3d& X) const { return to_camera(X).z() > 0; }
  // Unit direction in world coordinates of the ray through a pixel (distortion undone iteratively).
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;
  // 3×4 projection K[R|t] (ignores distortion).
  Eigen::Matrix<double, 3, 4> projection() const;
  bool has_distortion() const { return !dist.isZero(); }
};

} // namespace gv
