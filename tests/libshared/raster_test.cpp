#include "libshared/raster.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

// A pinhole of focal length 100 pixels, principal point (50, 50).
Eigen::Vector2d project(const Eigen::Vector3d& X) { return {100 * X.x() / X.z() + 50, 100 * X.y() / X.z() + 50}; }

TEST(Raster, WithSlackASquareOfTwoTrianglesCoversEveryCentreInsideItAndNoneOutside) {
  // Corners on pixel centres, so the border and the shared diagonal pass exactly through centres, where
  // the third weight (1 - w0 - w1) may round just below zero: the slack keeps them.
  std::vector<Eigen::Vector2d> pixel{{2, 2}, {8, 2}, {8, 8}, {2, 8}};
  const gv::Raster r(12, 12, pixel, {1, 1, 1, 1}, {{0, 1, 2}, {0, 2, 3}}, {}, 1e-9);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) {
      const bool inside = x >= 2 && x <= 8 && y >= 2 && y <= 8;
      ASSERT_EQ(r.triangle(x, y) >= 0, inside) << x << "," << y;
      if (!inside) {
        EXPECT_TRUE(std::isinf(r.depth(x, y)));
        continue;
      }
      // Above the diagonal the first triangle, below it the second; on it the first drawn keeps it.
      EXPECT_EQ(r.triangle(x, y), y <= x ? 0 : 1) << x << "," << y;
      const Eigen::Vector3d w = r.weights(x, y);
      const auto& c = r.corners(r.triangle(x, y));
      const Eigen::Vector2d p = w[0] * pixel[c[0]] + w[1] * pixel[c[1]] + w[2] * pixel[c[2]];
      EXPECT_NEAR(w.sum(), 1, 1e-12);
      EXPECT_NEAR((p - Eigen::Vector2d(x, y)).norm(), 0, 1e-12);
    }
}

TEST(Raster, DepthAndWeightsArePerspectiveCorrect) {
  const std::vector<Eigen::Vector3d> X{{-0.3, -0.2, 1.0}, {0.4, -0.25, 2.5}, {0.05, 0.35, 4.0}};
  std::vector<Eigen::Vector2d> pixel;
  std::vector<double> z;
  for (const auto& p : X) pixel.push_back(project(p)), z.push_back(p.z());
  const gv::Raster r(100, 100, pixel, z, {{0, 1, 2}});
  const Eigen::Vector3d n = (X[1] - X[0]).cross(X[2] - X[0]);
  int covered = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      if (r.triangle(x, y) < 0) continue;
      ++covered;
      // Where the ray through the pixel centre meets the triangle's plane.
      const Eigen::Vector3d ray((x - 50) / 100.0, (y - 50) / 100.0, 1);
      const Eigen::Vector3d hit = ray * (n.dot(X[0]) / n.dot(ray));
      EXPECT_NEAR(r.depth(x, y), hit.z(), 1e-6 * hit.z());
      const Eigen::Vector3d w = r.weights(x, y);
      EXPECT_NEAR((w[0] * X[0] + w[1] * X[1] + w[2] * X[2] - hit).norm(), 0, 1e-9);
    }
  EXPECT_GT(covered, 500);
}

TEST(Raster, TheNearerTriangleWinsAndALeftOutOneIsNotDrawn) {
  std::vector<Eigen::Vector2d> pixel{{0, 0}, {9, 0}, {0, 9}, {0, 0}, {9, 0}, {0, 9}};
  const gv::Raster both(10, 10, pixel, {3, 3, 3, 2, 2, 2}, {{0, 1, 2}, {3, 4, 5}});
  EXPECT_EQ(both.triangle(2, 2), 1);
  EXPECT_FLOAT_EQ(both.depth(2, 2), 2);
  const gv::Raster far_only(10, 10, pixel, {3, 3, 3, 2, 2, 2}, {{0, 1, 2}, {3, 4, 5}}, {true, false});
  EXPECT_EQ(far_only.triangle(2, 2), 0);
  EXPECT_FLOAT_EQ(far_only.depth(2, 2), 3);
}

TEST(Raster, ACornerOutsideTheVerticesIsRefused) {
  EXPECT_THROW(gv::Raster(4, 4, {{0, 0}, {1, 0}, {0, 1}}, {1, 1, 1}, {{0, 1, 3}}), std::invalid_argument);
  EXPECT_THROW(gv::Raster(4, 4, {{0, 0}, {1, 0}, {0, 1}}, {1, 1, 1}, {{0, 1, 2}}, {true, true}), std::invalid_argument);
}

} // namespace
