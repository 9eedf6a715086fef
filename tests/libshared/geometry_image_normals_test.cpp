#include "libshared/geometry_image_normals.h"

#include "libshared/octahedral.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

std::vector<Eigen::Vector3f> ellipsoid(int N, const Eigen::Vector3d& axes) {
  std::vector<Eigen::Vector3f> p;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) p.push_back(axes.cwiseProduct(gv::octahedral_direction(r, c, N)).cast<float>());
  return p;
}

TEST(GeometryImageNormals, SphereNormalsAreItsDirections) {
  for (int N : {17, 65}) {
    auto normal = gv::geometry_image_normals(ellipsoid(N, {1, 1, 1}), N);
    double worst = 0;
    for (int i = 0; i < N * N; ++i) {
      EXPECT_NEAR(normal[i].norm(), 1, 1e-6);
      double angle = std::acos(std::min(1.0, normal[i].cast<double>().dot(gv::octahedral_direction(i / N, i % N, N))));
      worst = std::max(worst, angle);
    }
    // Outward everywhere, and closer with a finer grid, seams and corners included.
    EXPECT_LT(worst, N == 17 ? 0.08 : 0.02) << N;
  }
}

TEST(GeometryImageNormals, EllipsoidNormalsAndSeams) {
  int N = 33;
  Eigen::Vector3d axes(0.3, 0.2, 0.9);
  auto normal = gv::geometry_image_normals(ellipsoid(N, axes), N);
  for (int i = 0; i < N * N; ++i) {
    Eigen::Vector3d d = gv::octahedral_direction(i / N, i % N, N);
    Eigen::Vector3d exact = d.cwiseQuotient(axes).normalized(); // gradient of the implicit form
    EXPECT_GT(normal[i].cast<double>().dot(exact), std::cos(0.15)) << i;
    EXPECT_EQ(normal[i], normal[gv::octahedral_mirror(i, N)]) << i;
  }
  EXPECT_EQ(normal[0], normal[N * N - 1]);
  EXPECT_EQ(normal[N - 1], normal[(N - 1) * N]);
}

TEST(GeometryImageNormals, CollapsedSurfaceFallsBackToTheDirection) {
  int N = 5;
  std::vector<Eigen::Vector3f> point(N * N, Eigen::Vector3f(1, 2, 3));
  auto normal = gv::geometry_image_normals(point, N);
  for (int i = 0; i < N * N; ++i)
    EXPECT_NEAR((normal[i].cast<double>() - gv::octahedral_direction(i / N, i % N, N)).norm(), 0, 1e-6);
}

} // namespace
