#include "libshared/point_mesh_distance.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using Eigen::Vector3d;

// An independent reference: the closest point is either the projection onto the plane, when it falls
// inside, or the nearest point of the three edges.
double reference_squared_distance(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  auto segment = [&](const Vector3d& x, const Vector3d& y) {
    Vector3d d = y - x;
    double t = d.squaredNorm() > 0 ? std::clamp((p - x).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - (x + t * d)).squaredNorm();
  };
  double best = std::min({segment(a, b), segment(b, c), segment(c, a)});
  Vector3d n = (b - a).cross(c - a);
  if (n.squaredNorm() == 0) return best;
  Vector3d q = p - n * (p - a).dot(n) / n.squaredNorm();
  bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                (a - c).cross(q - c).dot(n) >= 0;
  return inside ? std::min(best, (p - q).squaredNorm()) : best;
}

double brute_force(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (long f = 0; f < F.rows(); ++f)
    best = std::min(best, reference_squared_distance(p, V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))));
  return best;
}

// A triangle soup of small random triangles in the unit cube, the hard case for a tree (overlapping boxes).
void random_soup(int faces, std::mt19937& rng, Eigen::MatrixX3d& V, Eigen::MatrixX3i& F) {
  std::uniform_real_distribution<double> u(0, 1), small(-0.1, 0.1);
  V.resize(3 * faces, 3);
  F.resize(faces, 3);
  for (int f = 0; f < faces; ++f) {
    Vector3d centre(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) {
      V.row(3 * f + k) = (centre + Vector3d(small(rng), small(rng), small(rng))).transpose();
      F(f, k) = 3 * f + k;
    }
  }
}

// A closed latitude–longitude sphere of radius 1, a surface like the ones gv-diff compares.
void uv_sphere(int rings, int sectors, Eigen::MatrixX3d& V, Eigen::MatrixX3i& F) {
  V.resize(2 + (rings - 1) * sectors, 3);
  V.row(0) << 0, 0, 1;
  V.row(1) << 0, 0, -1;
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < sectors; ++s) {
      double theta = M_PI * r / rings, phi = 2 * M_PI * s / sectors;
      V.row(2 + (r - 1) * sectors + s) << std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
          std::cos(theta);
    }
  auto at = [&](int r, int s) { return 2 + (r - 1) * sectors + (s % sectors); };
  std::vector<Eigen::Vector3i> faces;
  for (int s = 0; s < sectors; ++s) {
    faces.emplace_back(0, at(1, s), at(1, s + 1));
    faces.emplace_back(1, at(rings - 1, s + 1), at(rings - 1, s));
    for (int r = 1; r + 1 < rings; ++r) {
      faces.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      faces.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  F.resize(static_cast<long>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) F.row(static_cast<long>(i)) = faces[i].transpose();
}

Eigen::MatrixX3d random_points(int n, double lo, double hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::MatrixX3d Q(n, 3);
  for (int i = 0; i < n; ++i) Q.row(i) << u(rng), u(rng), u(rng);
  return Q;
}

void expect_matches_brute_force(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& Q) {
  gv::PointMeshDistance surface(V, F);
  auto closest = surface.closest(Q);
  ASSERT_EQ(closest.size(), static_cast<std::size_t>(Q.rows()));
  for (long i = 0; i < Q.rows(); ++i) {
    Vector3d p = Q.row(i).transpose();
    double expected = brute_force(V, F, p);
    const auto& c = closest[static_cast<std::size_t>(i)];
    EXPECT_NEAR(c.squared_distance, expected, 1e-12 * (1 + expected)) << "query " << i;
    ASSERT_GE(c.face, 0);
    // The reported point is on the reported face and at the reported distance.
    Vector3d a = V.row(F(c.face, 0)), b = V.row(F(c.face, 1)), cc = V.row(F(c.face, 2));
    EXPECT_NEAR(reference_squared_distance(c.point, a, b, cc), 0, 1e-20);
    EXPECT_NEAR((p - c.point).squaredNorm(), c.squared_distance, 1e-12 * (1 + expected));
  }
}

} // namespace

TEST(PointMeshDistance, MatchesBruteForceOnRandomSoups) {
  std::mt19937 rng(7);
  for (int faces : {1, 3, 17, 500}) {
    Eigen::MatrixX3d V;
    Eigen::MatrixX3i F;
    random_soup(faces, rng, V, F);
    expect_matches_brute_force(V, F, random_points(300, -0.5, 1.5, rng));
  }
}

TEST(PointMeshDistance, MatchesBruteForceOnASphere) {
  std::mt19937 rng(11);
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  uv_sphere(24, 48, V, F);
  expect_matches_brute_force(V, F, random_points(1000, -1.5, 1.5, rng));
  // Points on the mesh itself are at distance zero.
  gv::PointMeshDistance surface(V, F);
  for (long v = 0; v < V.rows(); v += 37) EXPECT_EQ(surface.closest(Vector3d(V.row(v))).squared_distance, 0);
}

TEST(PointMeshDistance, HeightAboveATriangleIsExact) {
  Eigen::MatrixX3d V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixX3i F(1, 3);
  F << 0, 1, 2;
  gv::PointMeshDistance surface(V, F);
  auto c = surface.closest(Vector3d(0.25, 0.25, 0.125));
  EXPECT_EQ(c.squared_distance, 0.125 * 0.125);
  EXPECT_EQ(c.face, 0);
  EXPECT_EQ(c.point, Vector3d(0.25, 0.25, 0));
  // Beyond corner b, the corner itself is closest.
  EXPECT_EQ(surface.closest(Vector3d(2, -1, 0)).point, Vector3d(1, 0, 0));
}

TEST(PointMeshDistance, DegenerateTrianglesAreTheirEdges) {
  Eigen::MatrixX3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 5, 5, 5;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2,  // collinear
      3, 3, 3;   // a point
  gv::PointMeshDistance surface(V, F);
  auto c = surface.closest(Vector3d(1.5, 2, 0));
  EXPECT_EQ(c.squared_distance, 4);
  EXPECT_EQ(c.face, 0);
  EXPECT_EQ(surface.closest(Vector3d(5, 5, 6)).squared_distance, 1);
  EXPECT_TRUE(std::isfinite(surface.closest(Vector3d(0.5, 0, 0)).squared_distance));
}

TEST(PointMeshDistance, EmptyMeshHasNoClosestPoint) {
  gv::PointMeshDistance surface(Eigen::MatrixX3d(0, 3), Eigen::MatrixX3i(0, 3));
  auto c = surface.closest(Vector3d(1, 2, 3));
  EXPECT_TRUE(std::isinf(c.squared_distance));
  EXPECT_EQ(c.face, -1);
}

TEST(PointMeshDistance, RejectsFacesPastTheVertices) {
  Eigen::MatrixX3d V(3, 3);
  V.setZero();
  Eigen::MatrixX3i F(1, 3);
  F << 0, 1, 3;
  EXPECT_THROW(gv::PointMeshDistance(V, F), std::invalid_argument);
  F << 0, -1, 2;
  EXPECT_THROW(gv::PointMeshDistance(V, F), std::invalid_argument);
}

TEST(PointMeshDistance, BatchEqualsSingleQueries) {
  std::mt19937 rng(3);
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  random_soup(2000, rng, V, F);
  gv::PointMeshDistance surface(V, F);
  Eigen::MatrixX3d Q = random_points(2000, 0, 1, rng);
  auto batch = surface.closest(Q);
  for (long i = 0; i < Q.rows(); ++i) {
    auto one = surface.closest(Vector3d(Q.row(i)));
    EXPECT_EQ(batch[static_cast<std::size_t>(i)].squared_distance, one.squared_distance);
    EXPECT_EQ(batch[static_cast<std::size_t>(i)].face, one.face);
  }
}
