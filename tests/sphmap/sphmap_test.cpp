// Property tests of gv-sphmap's stage: every map is an embedding (no flipped spherical triangle, signed
// area 4π), on small generated shapes and on every mesh in ../shared/data/meshes.
#include "formats/mesh.h"
#include "libshared/error.h"
#include "libshared/mesh_topology.h"
#include "libshared/spherical_area.h"
#include "libshared/spherical_positive.h"
#include "tools/gv-sphmap/kernel.h"
#include "tools/gv-sphmap/map_quality.h"
#include "tools/gv-sphmap/progressive_mesh.h"
#include "tools/gv-sphmap/repair.h"
#include "tools/gv-sphmap/sphmap.h"
#include "tools/gv-synth/actor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>

namespace gv::sphmap {
namespace {

// An octahedron pulled out along +x into a long spike, refined by midpoint splits: genus 0 with one
// narrow limb.
Mesh spike(int levels) {
  Mesh m;
  std::vector<Mesh::VertexHandle> v;
  for (Vec3 p : {Vec3(6, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)})
    v.push_back(m.add_vertex(p));
  int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (auto& t : f) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  for (int l = 0; l < levels; ++l) {
    std::vector<Mesh::EdgeHandle> edges(m.edges().begin(), m.edges().end());
    for (auto e : edges) {
      auto h = m.halfedge_handle(e, 0);
      auto p = 0.5 * (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h)));
      m.split(e, m.add_vertex(p));
    }
  }
  m.garbage_collection();
  m.update_normals();
  return m;
}

void expect_embedding(const Mesh& mesh, const std::vector<Vec3>& sphere) {
  ASSERT_EQ(sphere.size(), mesh.n_vertices());
  for (auto& s : sphere) ASSERT_NEAR(s.norm(), 1.0, 1e-12);
  MapQuality q = map_quality(mesh, sphere);
  EXPECT_EQ(q.embedding.folded, 0);
  EXPECT_NEAR(q.embedding.coverage, 1.0, 1e-9);
  EXPECT_GT(q.min_area, 0.0);
}

TEST(Sphmap, TetrahedronIsItsOwnBase) {
  Mesh m = spike(0);
  ProgressiveMesh pm = simplify_to_tetrahedron(m);
  EXPECT_EQ(pm.splits.size(), m.n_vertices() - 4);
  EXPECT_EQ(pm.base_faces.size(), 4u);
}

TEST(Sphmap, SpikeIsAnEmbedding) {
  for (int levels : {0, 1, 2, 3}) {
    Mesh m = spike(levels);
    expect_embedding(m, spherical_map(m));
  }
}

TEST(Sphmap, SameResultTwice) {
  Mesh m = spike(3);
  EXPECT_EQ(spherical_map(m), spherical_map(m));
}

TEST(Sphmap, NoOptimisationIsStillAnEmbedding) {
  Mesh m = spike(3);
  SphmapOptions o;
  o.level_sweeps = 0;
  o.final_sweeps = 0;
  expect_embedding(m, spherical_map(m, o));
}

TEST(Kernel, SplitLandsInsideTheRing) {
  // A vertex split off the north pole of a ring of six around it.
  Vec3 anchor(0, 0, 1);
  std::vector<Vec3> ring;
  for (int k = 0; k < 6; ++k)
    ring.push_back(Vec3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 1.0).normalized());
  // The new vertex keeps ring[0..3] and the anchor as its ring.
  std::vector<RingEdge> edges = {{ring[0], ring[1]}, {ring[1], ring[2]}, {ring[2], ring[3]},
                                 {ring[3], anchor}, {anchor, ring[0]}};
  Vec3 p = split_position(anchor, edges);
  EXPECT_TRUE(in_kernel(p, edges));
  EXPECT_NEAR(p.norm(), 1.0, 1e-12);
}

TEST(Topology, ProblemsAreNamedWithNumbers) {
  MeshTopology t;
  t.components = 1;
  EXPECT_EQ(topology_problem(t), "");
  t.genus = 2;
  EXPECT_EQ(topology_problem(t), "not a closed genus-0 surface: genus 2");
  t.genus = 0;
  t.boundary_loops = 3;
  EXPECT_EQ(topology_problem(t), "not a closed genus-0 surface: 3 boundary loops");
  t.boundary_loops = 0;
  t.components = 2;
  EXPECT_EQ(topology_problem(t), "not a closed genus-0 surface: 2 components");
}

TEST(Repair, ClosesAHole) {
  Mesh m = spike(1);
  m.delete_face(*m.faces().begin(), false);
  m.garbage_collection();
  EXPECT_FALSE(mesh_topology(m).sphere_like());
  EXPECT_EQ(repair_mesh(m), "closed 1 hole");
  EXPECT_TRUE(mesh_topology(m).sphere_like());
  expect_embedding(m, spherical_map(m));
}

// gv-synth's actor, coarsely sampled (12k faces): a whole person, hands and feet the narrowest parts,
// without the data folder.
TEST(Sphmap, SyntheticActorIsAnEmbedding) {
  Mesh actor = synth::make_actor(1, 0.036).rest;
  ASSERT_TRUE(mesh_topology(actor).sphere_like());
  expect_embedding(actor, spherical_map(actor));
}

// The share of the sphere that the most curved tenth of the faces gets: the faces whose corner normals
// differ most.
double curved_share(Mesh mesh, const std::vector<Vec3>& sphere) {
  mesh.update_normals();
  std::vector<std::pair<double, double>> turn_area;
  for (auto f : mesh.faces()) {
    std::vector<int> c;
    for (auto v : mesh.fv_range(f)) c.push_back(v.idx());
    Vec3 n[3];
    for (int k = 0; k < 3; ++k) n[k] = mesh.normal(Mesh::VertexHandle(c[k]));
    double turn = (n[0] - n[1]).sqrnorm() + (n[1] - n[2]).sqrnorm() + (n[2] - n[0]).sqrnorm();
    turn_area.emplace_back(turn, spherical_area(sphere[c[0]], sphere[c[1]], sphere[c[2]]));
  }
  std::sort(turn_area.begin(), turn_area.end(), std::greater<>());
  double share = 0;
  for (std::size_t k = 0; k < turn_area.size() / 10; ++k) share += turn_area[k].second;
  return share / (4 * M_PI);
}

// The normal term of the stretch (on by default) gives the curved parts (the actor's hands, feet, face and
// the folds between limbs and body) more of the sphere, and the map stays an embedding. On the 12k-face
// actor it raises their share by a fifth.
TEST(Sphmap, NormalTermGivesCurvedFacesMoreRoom) {
  Mesh actor = synth::make_actor(1, 0.036).rest;
  SphmapOptions geometric;
  geometric.normal_weight = 0;
  auto plain = spherical_map(actor, geometric);
  auto turned = spherical_map(actor);
  expect_embedding(actor, turned);
  double before = curved_share(actor, plain), after = curved_share(actor, turned);
  std::cout << "most curved tenth of the faces: " << before << " of the sphere, " << after
            << " with the normal term\n";
  EXPECT_GT(after, 1.1 * before);
}

// Every test mesh of ../shared/data/meshes, and Hoppe's reference maps beside ours for the figures.
TEST(Sphmap, DataMeshesAreEmbeddings) {
  std::filesystem::path dir = std::filesystem::path(GV_SOURCE_DIR) / ".." / "shared" / "data" / "meshes";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "needs " << dir << " (../shared/data is not here)";
  for (const char* name : {"spot_triangulated", "bunny_closed_stanford", "person_mc_h10mm", "person_mc_h7p5mm"}) {
    SCOPED_TRACE(name);
    Mesh mesh = read_mesh((dir / (std::string(name) + ".obj")).string());
    ASSERT_TRUE(mesh_topology(mesh).sphere_like());
    SphmapOptions o;
    o.final_sweeps = 10; // the property does not depend on it; CI time does
    auto sphere = spherical_map(mesh, o);
    expect_embedding(mesh, sphere);
    // The marching-cubes slivers (faces under 1e-10 m²) keep their margin whichever corner judges them.
    for (auto f : mesh.faces()) {
      if (!(mesh.calc_face_area(f) < 1e-10)) continue;
      std::array<Vec3, 3> s;
      int k = 0;
      for (auto v : mesh.fv_range(f)) s[static_cast<std::size_t>(k++)] = sphere[static_cast<std::size_t>(v.idx())];
      EXPECT_TRUE(spherical_positive(s[0], s[1], s[2]) && spherical_positive(s[1], s[2], s[0]) &&
                  spherical_positive(s[2], s[0], s[1]))
          << "face " << f.idx();
    }
    MapQuality q = map_quality(mesh, sphere);
    std::cout << name << ": ours  flipped " << q.embedding.folded << " area/4pi " << q.embedding.coverage << " D max/min "
              << q.density_ratio << " D cv " << q.density_cv << " L2 stretch " << q.l2_stretch << "\n";
  }
}

} // namespace
} // namespace gv::sphmap
