#include "tools/gv-mc/marching_cubes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>
#include <random>

namespace {

gv::VoxelGrid grid_of(int n, double voxel, const std::function<float(const Eigen::Vector3d&)>& f) {
  gv::VoxelGrid g;
  g.voxel = voxel;
  g.dims = Eigen::Vector3i::Constant(n);
  g.origin = Eigen::Vector3d::Constant(-voxel * (n - 1) / 2);
  g.value.resize(static_cast<std::size_t>(n) * n * n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) g.value[g.index(x, y, z)] = f(g.centre(x, y, z));
  return g;
}

// Every edge is used exactly twice, once in each direction: closed, manifold along edges, oriented.
void expect_closed_and_oriented(const gv::TriangleSoup& s) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    ASSERT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used " << n << " times one way";
    ASSERT_EQ(directed.count({e.second, e.first}), 1u) << "boundary edge";
  }
}

double signed_volume(const gv::TriangleSoup& s) {
  double v = 0;
  for (const auto& t : s.triangles)
    v += s.vertices[t[0]].dot(s.vertices[t[1]].cross(s.vertices[t[2]])) / 6;
  return v;
}

long euler(const gv::TriangleSoup& s) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return static_cast<long>(s.vertices.size()) - static_cast<long>(edges.size()) +
         static_cast<long>(s.triangles.size());
}

} // namespace

TEST(MarchingCubes, EveryCaseIsClosedAndOriented) {
  // Random binary grids exercise all 256 cases, the ambiguous ones included.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    gv::VoxelGrid g = grid_of(6, 1.0, [&](const Eigen::Vector3d&) { return static_cast<float>(rng() % 2); });
    gv::TriangleSoup s = gv::marching_cubes(g, 0.5f);
    expect_closed_and_oriented(s);
    EXPECT_GT(signed_volume(s), 0);
  }
}

TEST(MarchingCubes, LongRowsOfEveryDensityAreClosedAndOriented) {
  // Rows longer than the chunks the comparisons are made in, with a ragged end, at densities from
  // almost empty to almost full, so that a row's range starts and ends anywhere in a chunk.
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    gv::VoxelGrid g;
    g.voxel = 1.0;
    g.dims = Eigen::Vector3i(37, 5, 4);
    const unsigned density = 1 + trial * 5;
    for (int i = 0; i < g.dims.prod(); ++i) g.value.push_back(rng() % 100 < density ? 1.0f : 0.0f);
    gv::TriangleSoup s = gv::marching_cubes(g, 0.5f);
    expect_closed_and_oriented(s);
    EXPECT_GT(signed_volume(s), 0);
  }
}

TEST(MarchingCubes, SphereIsAccurateGenusZeroAndOutward) {
  const double r = 0.3, h = 0.02;
  // A fractional occupancy like gv-hull's: the surface passes through value 0.5.
  gv::VoxelGrid g = grid_of(40, h, [&](const Eigen::Vector3d& p) {
    return static_cast<float>(std::clamp(0.5 - (p.norm() - r) / h, 0.0, 1.0));
  });
  gv::TriangleSoup s = gv::marching_cubes(g, 0.5f);
  expect_closed_and_oriented(s);
  EXPECT_EQ(euler(s), 2);
  double worst = 0;
  for (const auto& v : s.vertices) worst = std::max(worst, std::abs(v.norm() - r));
  EXPECT_LT(worst, 0.1 * h);
  EXPECT_NEAR(signed_volume(s), 4.0 / 3 * M_PI * r * r * r, 0.01 * 4.0 / 3 * M_PI * r * r * r);
  for (const auto& t : s.triangles) {
    Eigen::Vector3d n = (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]);
    EXPECT_GT(n.norm(), 0);
    EXPECT_GT(n.dot(s.vertices[t[0]]), 0);
  }
}

TEST(MarchingCubes, TorusHasGenusOne) {
  gv::VoxelGrid g = grid_of(40, 0.02, [](const Eigen::Vector3d& p) {
    double q = std::hypot(p.x(), p.y()) - 0.25;
    return static_cast<float>(std::hypot(q, p.z()) < 0.1);
  });
  gv::TriangleSoup s = gv::marching_cubes(g, 0.5f);
  expect_closed_and_oriented(s);
  EXPECT_EQ(euler(s), 0);
}

TEST(MarchingCubes, SurfaceAtTheGridEdgeIsClosed) {
  gv::VoxelGrid g = grid_of(5, 1.0, [](const Eigen::Vector3d&) { return 1.0f; });
  gv::TriangleSoup s = gv::marching_cubes(g, 0.5f);
  expect_closed_and_oriented(s);
  EXPECT_EQ(euler(s), 2);
}
