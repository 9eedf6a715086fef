#include "libshared/camera.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace {

gv::Camera lens(double skew) {
  gv::Camera c;
  c.name = "c";
  c.width = 640;
  c.height = 480;
  c.K << 800, skew, 321.5, 0, 790, 238.25, 0, 0, 1;
  c.dist << -0.28, 0.11, 0.0012, -0.0007, -0.02;
  c.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, -0.4).normalized()).toRotationMatrix();
  c.t = Eigen::Vector3d(0.1, -0.2, 3);
  return c;
}

std::vector<Eigen::Vector3d> points() {
  std::vector<Eigen::Vector3d> X;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k) X.emplace_back(0.25 * i, 0.2 * j, 0.3 * k);
  return X;
}

TEST(Camera, ProjectAgreesWithOpenCV) {
  const gv::Camera c = lens(0);
  cv::Mat K, dist, R, rvec, t;
  cv::eigen2cv(c.K, K);
  cv::eigen2cv(Eigen::Matrix<double, 1, 5>(c.dist.transpose()), dist);
  cv::eigen2cv(c.R, R);
  cv::Rodrigues(R, rvec);
  cv::eigen2cv(c.t, t);
  std::vector<cv::Point3d> world;
  for (const auto& X : points()) world.emplace_back(X.x(), X.y(), X.z());
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(world, rvec, t, K, dist, pixels);
  for (size_t i = 0; i < world.size(); ++i) {
    const Eigen::Vector2d p = c.project(points()[i]);
    EXPECT_NEAR(p.x(), pixels[i].x, 1e-9);
    EXPECT_NEAR(p.y(), pixels[i].y, 1e-9);
  }
}

TEST(Camera, SkewIsApplied) {
  const gv::Camera straight = lens(0), skewed = lens(-1.5);
  const Eigen::Vector3d X(0.3, -0.4, 0.2);
  const Eigen::Vector2d a = straight.project(X), b = skewed.project(X);
  const double yd = (a.y() - straight.K(1, 2)) / straight.K(1, 1);
  EXPECT_NEAR(b.x() - a.x(), -1.5 * yd, 1e-12);
  EXPECT_DOUBLE_EQ(b.y(), a.y());
}

TEST(Camera, RayUndoesProjection) {
  for (double skew : {0.0, -1.5}) {
    const gv::Camera c = lens(skew);
    for (double u = 0; u <= 640; u += 80)
      for (double v = 0; v <= 480; v += 60) {
        const Eigen::Vector2d pixel(u, v);
        const Eigen::Vector3d d = c.ray(pixel);
        EXPECT_NEAR(d.norm(), 1, 1e-12);
        const Eigen::Vector2d back = c.project(c.centre() + 2.5 * d);
        EXPECT_NEAR((back - pixel).norm(), 0, 1e-9) << "pixel " << u << " " << v;
      }
  }
}

TEST(Camera, CentreProjectionAndFront) {
  const gv::Camera c = lens(-0.5);
  EXPECT_LT((c.to_camera(c.centre())).norm(), 1e-12);
  gv::Camera linear = c;
  linear.dist.setZero();
  EXPECT_FALSE(linear.has_distortion());
  EXPECT_TRUE(c.has_distortion());
  const Eigen::Vector3d X(0.2, 0.1, -0.3);
  const Eigen::Vector3d x = linear.projection() * X.homogeneous();
  EXPECT_NEAR((x.hnormalized() - linear.project(X)).norm(), 0, 1e-9);
  EXPECT_TRUE(c.in_front(X));
  EXPECT_FALSE(c.in_front(c.centre() - c.R.row(2).transpose()));
}

} // namespace
