// SphereLocator against a scan of every triangle, and on the octahedron's triangles of 90°.
#include "libshared/octahedral.h"
#include "libshared/octahedral_grid.h"
#include "libshared/sphere_locator.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace gv {
namespace {

struct SphereMap {
  std::vector<Eigen::Vector3d> sphere;
  std::vector<std::array<int, 3>> faces;
};

// The octahedral grid of size n on the sphere, rotated off the axes so that no query lies on a cube
// face's edge by construction.
SphereMap rotated_grid(int n) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  OctahedralGrid grid = octahedral_grid(n);
  SphereMap m;
  for (int p : grid.pixel) m.sphere.push_back(R * octahedral_direction(p / n, p % n, n));
  m.faces = grid.triangles;
  return m;
}

Eigen::Vector3d hit_direction(const SphereMap& m, const SphereLocator::Hit& hit) {
  const auto& t = m.faces[static_cast<std::size_t>(hit.face)];
  return (hit.weights[0] * m.sphere[t[0]] + hit.weights[1] * m.sphere[t[1]] + hit.weights[2] * m.sphere[t[2]])
      .normalized();
}

TEST(SphereLocator, AgreesWithAScan) {
  SphereMap m = rotated_grid(17);
  SphereLocator locator(m.sphere, m.faces);
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  long previous = -1;
  for (int q = 0; q < 2000; ++q) {
    Eigen::Vector3d d(normal(random), normal(random), normal(random));
    d.normalize();
    auto hit = locator.locate(d);
    ASSERT_GE(hit.face, 0);
    EXPECT_NEAR(hit.weights.sum(), 1.0, 1e-12);
    EXPECT_GE(hit.weights.minCoeff(), 0.0);
    EXPECT_LT((hit_direction(m, hit) - d).norm(), 1e-12);
    // No other triangle holds d strictly inside.
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      if (static_cast<long>(f) == hit.face) continue;
      const auto& u = m.faces[f];
      const Eigen::Vector3d &a = m.sphere[u[0]], &b = m.sphere[u[1]], &c = m.sphere[u[2]];
      bool inside = d.dot(b.cross(c)) > 1e-9 && d.dot(c.cross(a)) > 1e-9 && d.dot(a.cross(b)) > 1e-9;
      ASSERT_FALSE(inside) << "query " << q << " also in face " << f;
    }
    // The walk from another query's answer ends in the same triangle.
    auto walked = locator.locate(d, previous);
    EXPECT_EQ(walked.face, hit.face);
    EXPECT_LT((walked.weights - hit.weights).norm(), 1e-14);
    previous = hit.face;
  }
}

TEST(SphereLocator, CoarseMeshWithLargeTriangles) {
  SphereMap m = rotated_grid(3); // the octahedron itself: triangles spanning 90°
  SphereLocator locator(m.sphere, m.faces);
  for (int r = 0; r < 33; ++r)
    for (int c = 0; c < 33; ++c) {
      Eigen::Vector3d d = octahedral_direction(r, c, 33);
      auto hit = locator.locate(d);
      ASSERT_GE(hit.weights.minCoeff(), 0.0);
      ASSERT_LT((hit_direction(m, hit) - d).norm(), 1e-12) << r << " " << c;
    }
}

} // namespace
} // namespace gv
