#include "libshared/camera.h"

#include <Eigen/Dense>

namespace gv {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;

// OpenCV's model on normalised coordinates (x/z, y/z): radial k1 k2 k3, tangential p1 p2.
Eigen::Vector2d distort(const Eigen::Vector2d& p, const Vec5& d) {
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  return {x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x),
          y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y};
}

Eigen::Matrix2d distort_jacobian(const Eigen::Vector2d& p, const Vec5& d) {
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  const double dradial = d[0] + r2 * (2 * d[1] + 3 * r2 * d[4]); // d radial / d r2
  Eigen::Matrix2d J;
  J(0, 0) = radial + 2 * x * x * dradial + 2 * d[2] * y + 6 * d[3] * x;
  J(0, 1) = 2 * x * y * dradial + 2 * d[2] * x + 2 * d[3] * y;
  J(1, 0) = 2 * x * y * dradial + 2 * d[2] * x + 2 * d[3] * y;
  J(1, 1) = radial + 2 * y * y * dradial + 6 * d[2] * y + 2 * d[3] * x;
  return J;
}

} // namespace

Eigen::Vector3d Camera::centre() const { return -R.transpose() * t; }

Eigen::Vector3d Camera::to_camera(const Eigen::Vector3d& X) const { return R * X + t; }

Eigen::Vector2d Camera::project(const Eigen::Vector3d& X) const {
  const Eigen::Vector3d x = to_camera(X);
  const Eigen::Vector2d n = distort(x.hnormalized(), dist);
  // The full K, skew term included: some calibrations (the Tsinghua dome's) have one.
  return (K * n.homogeneous()).hnormalized();
}

Eigen::Vector3d Camera::ray(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d target = (K.inverse() * pixel.homogeneous()).hnormalized();
  Eigen::Vector2d n = target;
  if (has_distortion()) {
    // Newton's method on distort(n) = target from the distorted point itself: it converges to machine
    // precision in a few steps for any lens a calibration produces, where OpenCV's fixed-point
    // iteration stops after 5 steps at a fraction of a pixel in the corners of a strong lens.
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector2d r = distort(n, dist) - target;
      if (r.squaredNorm() < 1e-30) break;
      n -= distort_jacobian(n, dist).partialPivLu().solve(r);
    }
  }
  return (R.transpose() * n.homogeneous()).normalized();
}

Eigen::Matrix<double, 3, 4> Camera::projection() const {
  Eigen::Matrix<double, 3, 4> P;
  P << R, t;
  return K * P;
}

} // namespace gv
