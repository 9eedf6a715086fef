#include "tools/gv-mc/genus_zero.h"

#include "libshared/mesh_topology.h"
#include "tools/gv-mc/marching_cubes.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

namespace {

gv::VoxelGrid grid_of(Eigen::Vector3i dims, double voxel, const std::function<float(const Eigen::Vector3d&)>& f) {
  gv::VoxelGrid g;
  g.voxel = voxel;
  g.dims = dims;
  g.origin = -voxel * (dims.cast<double>() - Eigen::Vector3d::Ones()) / 2;
  g.value.resize(static_cast<std::size_t>(dims.prod()));
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x) g.value[g.index(x, y, z)] = f(g.centre(x, y, z));
  return g;
}

gv::VoxelGrid cube_grid(int n, double voxel, const std::function<float(const Eigen::Vector3d&)>& f) {
  return grid_of(Eigen::Vector3i::Constant(n), voxel, f);
}

gv::MeshTopology surface_topology(const gv::VoxelGrid& g) {
  const gv::TriangleSoup soup = gv::marching_cubes(g, 0.5f);
  return gv::mesh_topology(gv::soup_arrays(soup));
}

long solid_voxels(const gv::VoxelGrid& g) {
  long n = 0;
  for (float v : g.value) n += v > 0.5f;
  return n;
}

// Empties every voxel outside the largest 6-component, so that the surface is that component's alone.
void keep_largest_component(gv::VoxelGrid& g) {
  const Eigen::Vector3i& d = g.dims;
  std::vector<int> label(g.value.size(), -1);
  std::vector<long> size;
  for (std::size_t start = 0; start < g.value.size(); ++start) {
    if (g.value[start] <= 0.5f || label[start] >= 0) continue;
    const int id = static_cast<int>(size.size());
    size.push_back(0);
    std::vector<std::size_t> stack{start};
    label[start] = id;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++size[id];
      const int x = static_cast<int>(i % d.x()), y = static_cast<int>(i / d.x() % d.y()),
                z = static_cast<int>(i / (static_cast<std::size_t>(d.x()) * d.y()));
      const int n[6][3] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z}, {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
      for (const auto& u : n) {
        if (u[0] < 0 || u[1] < 0 || u[2] < 0 || u[0] >= d.x() || u[1] >= d.y() || u[2] >= d.z()) continue;
        const std::size_t j = g.index(u[0], u[1], u[2]);
        if (g.value[j] > 0.5f && label[j] < 0) label[j] = id, stack.push_back(j);
      }
    }
  }
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  for (std::size_t i = 0; i < g.value.size(); ++i)
    if (label[i] != largest) g.value[i] = 0;
}

unsigned bit(int dx, int dy, int dz) { return 1u << ((dz + 1) * 9 + (dy + 1) * 3 + (dx + 1)); }

} // namespace

TEST(SimplePoint, LocalConfigurations) {
  EXPECT_FALSE(gv::is_simple_6_18(0)) << "an isolated voxel would be a new component";
  EXPECT_TRUE(gv::is_simple_6_18(bit(1, 0, 0)));
  EXPECT_FALSE(gv::is_simple_6_18(bit(1, 1, 0))) << "only 18-adjacent: a new 6-component";
  EXPECT_FALSE(gv::is_simple_6_18(bit(-1, 0, 0) | bit(1, 0, 0))) << "joins two components";
  EXPECT_TRUE(gv::is_simple_6_18(bit(-1, 0, 0) | bit(1, 0, 0) | bit(0, 1, 0) | bit(-1, 1, 0) | bit(1, 1, 0)));
  // Filling the hole of a ring in the plane z = 0 removes a tunnel.
  unsigned ring = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (dx != 0 || dy != 0) ring |= bit(dx, dy, 0);
  EXPECT_FALSE(gv::is_simple_6_18(ring));
  EXPECT_TRUE(gv::is_simple_6_18(ring & ~bit(1, 1, 0) & ~bit(1, 0, 0) & ~bit(1, -1, 0)));
  EXPECT_FALSE(gv::is_simple_6_18((1u << 27) - 1)) << "filling the last voxel of a cavity";
  EXPECT_TRUE(gv::is_simple_6_18(((1u << 27) - 1) & ~bit(0, 0, 1)));
}

TEST(GenusZero, TorusIsCutOnceAcrossItsTube) {
  const double h = 0.02, tube = 0.08;
  gv::VoxelGrid g = cube_grid(40, h, [&](const Eigen::Vector3d& p) {
    const double q = std::hypot(p.x(), p.y()) - 0.25;
    return static_cast<float>(std::hypot(q, p.z()) < tube);
  });
  ASSERT_EQ(surface_topology(g).genus, 1);
  const gv::GenusZeroReport r = gv::make_genus_zero(g, 0.5f);
  const gv::MeshTopology t = surface_topology(g);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(r.added, 0);
  // One cut a voxel or two thick across the tube.
  const double section = M_PI * tube * tube / (h * h);
  EXPECT_GT(r.removed, 0.5 * section);
  EXPECT_LT(r.removed, 2.5 * section);
}

TEST(GenusZero, RingOfTwoBlobsIsCutAtItsThinnerBridge) {
  // Two balls joined by a thick and a thin bridge: the handle is cut across the thin one, whose ends are
  // taken back a little, and nothing else changes.
  const double h = 0.01;
  auto inside = [](const Eigen::Vector3d& p) {
    const Eigen::Vector3d a(-0.15, 0, 0), b(0.15, 0, 0);
    if ((p - a).norm() < 0.1 || (p - b).norm() < 0.1) return true;
    const bool between = std::abs(p.x()) < 0.15;
    return between && (std::hypot(p.y() - 0.08, p.z()) < 0.05 || std::hypot(p.y() + 0.08, p.z()) < 0.025);
  };
  gv::VoxelGrid g = grid_of({50, 30, 26}, h, [&](const Eigen::Vector3d& p) { return static_cast<float>(inside(p)); });
  ASSERT_EQ(surface_topology(g).genus, 1);
  const gv::VoxelGrid before = g;
  const gv::GenusZeroReport r = gv::make_genus_zero(g, 0.5f);
  const gv::MeshTopology t = surface_topology(g);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(r.added, 0);
  const double thin_section = M_PI * 0.025 * 0.025 / (h * h);
  EXPECT_LT(r.removed, 8 * thin_section);
  for (std::size_t i = 0; i < g.value.size(); ++i)
    if (g.value[i] != before.value[i]) {
      const Eigen::Vector3d p = g.centre(static_cast<int>(i % 50), static_cast<int>(i / 50 % 30), static_cast<int>(i / 1500));
      EXPECT_LT(p.y(), 0) << "a voxel of the thick bridge was cut";
      EXPECT_GT(std::min((p - Eigen::Vector3d(-0.15, 0, 0)).norm(), (p - Eigen::Vector3d(0.15, 0, 0)).norm()), 0.1)
          << "a voxel of a ball was cut";
    }
}

TEST(GenusZero, CavityIsFilled) {
  const double h = 0.02;
  gv::VoxelGrid g = cube_grid(30, h, [](const Eigen::Vector3d& p) {
    const double r = p.norm();
    return static_cast<float>(r < 0.25 && r > 0.1);
  });
  ASSERT_EQ(surface_topology(g).components, 2);
  const long solid = solid_voxels(g);
  const gv::GenusZeroReport r = gv::make_genus_zero(g, 0.5f);
  const gv::MeshTopology t = surface_topology(g);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(r.removed, 0);
  EXPECT_GT(r.added, 0);
  EXPECT_EQ(solid_voxels(g), solid + r.added);
}

TEST(GenusZero, BallIsLeftExactlyAsItWas) {
  const double r = 0.3, h = 0.02;
  gv::VoxelGrid g = cube_grid(40, h, [&](const Eigen::Vector3d& p) {
    return static_cast<float>(std::clamp(0.5 - (p.norm() - r) / h, 0.0, 1.0));
  });
  // A second, smaller component stays as it is too.
  for (int z = 2; z < 5; ++z)
    for (int y = 2; y < 5; ++y) g.value[g.index(2, y, z)] = 1;
  const gv::VoxelGrid before = g;
  const gv::GenusZeroReport report = gv::make_genus_zero(g, 0.5f);
  EXPECT_EQ(report.removed, 0);
  EXPECT_EQ(report.added, 0);
  EXPECT_EQ(g.value, before.value);
}

// The simple-point test and the case table agree: whatever the occupancy, the repaired largest component
// meshes as one sphere.
TEST(GenusZero, RandomSolidsMeshAsSpheres) {
  std::mt19937 rng(11);
  int with_handles_or_cavities = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double density = 0.45 + 0.05 * (trial % 6);
    std::uniform_real_distribution<double> uniform(0, 1);
    gv::VoxelGrid g = cube_grid(6 + trial % 7, 1.0, [&](const Eigen::Vector3d&) {
      return static_cast<float>(uniform(rng) < density);
    });
    if (solid_voxels(g) == 0) continue;
    gv::VoxelGrid as_is = g;
    keep_largest_component(as_is);
    const gv::MeshTopology before = surface_topology(as_is);
    with_handles_or_cavities += before.genus > 0 || before.components > 1;
    gv::make_genus_zero(g, 0.5f);
    keep_largest_component(g);
    const gv::MeshTopology t = surface_topology(g);
    EXPECT_EQ(t.components, 1) << "trial " << trial;
    EXPECT_EQ(t.genus, 0) << "trial " << trial;
    EXPECT_TRUE(t.closed() && t.non_manifold_edges == 0) << "trial " << trial;
  }
  EXPECT_GT(with_handles_or_cavities, 25);
}
