// The spherical-triangle predicates and the one embedding check: right on triangles far below the
// rounding error of the plain triple product, and on the slivers of the data meshes' reference maps
// (../shared/data/meshes, skipped when absent).
#include "formats/mesh.h"
#include "libshared/sphere_embedding.h"
#include "libshared/spherical_area.h"
#include "libshared/spherical_orientation.h"
#include "libshared/spherical_positive.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <numbers>

namespace gv {
namespace {

using Vec3 = OpenMesh::Vec3d;

TEST(SphericalOrientation, TinyTrianglesAreJudgedRight) {
  // A spherical triangle of about 1e-20 sr, far below the rounding error of the plain triple product.
  Vec3 a = Vec3(0.3, 0.4, 1).normalized();
  Vec3 b = (a + Vec3(1e-10, 0, 0)).normalized(), c = (a + Vec3(0, 1e-10, 0)).normalized();
  bool ccw = dot(a, cross(b - a, c - a)) > 0;
  EXPECT_EQ(spherical_orientation(a, b, c) > 0, ccw);
  EXPECT_EQ(spherical_orientation(b, c, a) > 0, ccw);
  EXPECT_EQ(spherical_orientation(a, c, b) > 0, !ccw);
  EXPECT_EQ(spherical_positive(a, b, c), ccw);
  EXPECT_EQ(spherical_positive(c, a, b), ccw);
  EXPECT_GT(spherical_area(a, b, c) * (ccw ? 1 : -1), 0.0);
}

TEST(SphericalOrientation, EigenAndOpenMeshGiveTheSameBits) {
  Vec3 a = Vec3(0.3, 0.4, 1).normalized(), b = Vec3(-0.2, 0.9, 0.1).normalized(), c = Vec3(0.5, -0.1, 0.7).normalized();
  Eigen::Vector3d ea(a[0], a[1], a[2]), eb(b[0], b[1], b[2]), ec(c[0], c[1], c[2]);
  EXPECT_EQ(spherical_orientation(a, b, c), spherical_orientation(ea, eb, ec));
  EXPECT_EQ(spherical_area(a, b, c), spherical_area(ea, eb, ec));
  EXPECT_EQ(spherical_positive(a, b, c), spherical_positive(ea, eb, ec));
}

// The regular octahedron on the unit sphere, counter-clockwise seen from outside.
std::vector<Vec3> octahedron_sphere() {
  return {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
}
const std::vector<std::array<int, 3>> kOctahedronFaces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                                          {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

TEST(SphereEmbedding, OctahedronIsOne) {
  SphereEmbedding e = sphere_embedding(octahedron_sphere(), kOctahedronFaces);
  EXPECT_EQ(e.faces, 8);
  EXPECT_EQ(e.folded, 0);
  EXPECT_NEAR(e.coverage, 1.0, 1e-15);
  EXPECT_TRUE(e.embedding());
  EXPECT_EQ(e.problem(), "");
}

TEST(SphereEmbedding, NamesFoldsAndCoverage) {
  // Reflected through a plane: every face turns clockwise.
  auto mirrored = octahedron_sphere();
  for (auto& p : mirrored) p[0] = -p[0];
  SphereEmbedding folded = sphere_embedding(mirrored, kOctahedronFaces);
  EXPECT_EQ(folded.folded, 8);
  EXPECT_FALSE(folded.embedding());
  EXPECT_EQ(folded.problem(), "is not an embedding: 8 of 8 triangles folded or degenerate");
  // Twice round the sphere: the faces listed twice, all positive.
  auto twice = kOctahedronFaces;
  twice.insert(twice.end(), kOctahedronFaces.begin(), kOctahedronFaces.end());
  SphereEmbedding doubled = sphere_embedding(octahedron_sphere(), twice);
  EXPECT_EQ(doubled.folded, 0);
  EXPECT_NEAR(doubled.coverage, 2.0, 1e-12);
  EXPECT_EQ(doubled.problem(), "covers the sphere 2.000000 times, not once");
  EXPECT_EQ(sphere_embedding(octahedron_sphere(), {}).problem(), "has no faces");
}

TEST(SphereEmbedding, EigenVectorsGiveTheSameVerdict) {
  std::vector<Eigen::Vector3d> sphere;
  for (const Vec3& p : octahedron_sphere()) sphere.emplace_back(p[0], p[1], p[2]);
  SphereEmbedding e = sphere_embedding(sphere, kOctahedronFaces);
  EXPECT_EQ(e.folded, 0);
  EXPECT_EQ(e.coverage, sphere_embedding(octahedron_sphere(), kOctahedronFaces).coverage);
}

struct SphereMap {
  std::vector<Vec3> sphere;
  std::vector<std::array<int, 3>> faces;
};

SphereMap sphere_map(const Mesh& map) {
  SphereMap m;
  for (auto v : map.vertices()) m.sphere.push_back(map.point(v).normalized());
  for (auto f : map.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : map.fv_range(f)) t[static_cast<std::size_t>(k++)] = v.idx();
    m.faces.push_back(t);
  }
  return m;
}

// The reference maps of the data meshes (Hoppe's SphereParam, same vertices and faces as the meshes) are
// embeddings, and the marching-cubes slivers of the person meshes (faces under 1e-10 m², edges down to
// 1e-7 m) are judged positive whichever corner the determinant starts from, and negative reversed.
TEST(SphereEmbedding, DataMeshSliversAreJudgedByTheirShape) {
  std::filesystem::path dir = std::filesystem::path(GV_SOURCE_DIR) / ".." / "shared" / "data" / "meshes";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "needs " << dir << " (../shared/data is not here)";
  for (const char* name : {"bunny_closed_stanford", "person_mc_h10mm", "person_mc_h7p5mm"}) {
    SCOPED_TRACE(name);
    const Mesh surface = read_mesh((dir / (std::string(name) + ".obj")).string());
    const SphereMap m = sphere_map(read_mesh((dir / (std::string(name) + ".sph_mplSphereParam.obj")).string()));
    ASSERT_EQ(m.faces.size(), surface.n_faces());
    SphereEmbedding e = sphere_embedding(m.sphere, m.faces);
    EXPECT_TRUE(e.embedding()) << e.problem();
    long slivers = 0;
    double smallest = 4 * std::numbers::pi;
    for (auto f : surface.faces()) {
      if (!(surface.calc_face_area(f) < 1e-10)) continue;
      ++slivers;
      const auto& t = m.faces[static_cast<std::size_t>(f.idx())];
      const Vec3 &a = m.sphere[t[0]], &b = m.sphere[t[1]], &c = m.sphere[t[2]];
      EXPECT_GT(spherical_orientation(a, b, c), 0.0);
      EXPECT_GT(spherical_orientation(b, c, a), 0.0);
      EXPECT_GT(spherical_orientation(c, a, b), 0.0);
      EXPECT_LT(spherical_orientation(a, c, b), 0.0);
      smallest = std::min(smallest, spherical_area(a, b, c));
    }
    if (!std::string(name).starts_with("person")) continue;
    EXPECT_GT(slivers, 10);
    std::cout << name << ": " << m.faces.size() << " faces, " << slivers << " slivers under 1e-10 m², the "
              << "smallest " << smallest << " sr on the sphere\n";
  }
}

} // namespace
} // namespace gv
