#include "libshared/mesh_topology.h"

#include "formats/mesh.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>

namespace fs = std::filesystem;

namespace {

gv::MeshTopology generated(const std::string& kind) {
  fs::path dir = fs::temp_directory_path() / ("gv-topology-" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  std::string path = (dir / (kind + ".ply")).string();
  std::string command = std::string(GV_BINARY_DIR) + "/bin/gv-testgen mesh " + kind + " " + path;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  gv::MeshArrays raw = gv::read_raw_mesh(path);
  fs::remove_all(dir);
  return gv::mesh_topology(raw);
}

} // namespace

TEST(MeshTopology, Sphere) {
  auto t = generated("sphere");
  EXPECT_EQ(t.vertices, 162);
  EXPECT_EQ(t.faces, 320);
  EXPECT_EQ(t.edges, 480);
  EXPECT_EQ(t.euler, 2);
  EXPECT_TRUE(t.sphere_like());
}

TEST(MeshTopology, Torus) {
  auto t = generated("torus");
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.genus, 1);
  EXPECT_TRUE(t.closed() && t.manifold());
  EXPECT_EQ(t.components, 1);
}

TEST(MeshTopology, OpenCylinderHasTwoBoundaryLoops) {
  auto t = generated("open-cylinder");
  EXPECT_EQ(t.boundary_loops, 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.euler, 0);
  EXPECT_TRUE(t.manifold());
}

TEST(MeshTopology, TwoSpheresAreTwoComponents) {
  auto t = generated("two-spheres");
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.euler, 4);
  EXPECT_EQ(t.genus, 0);
  EXPECT_FALSE(t.sphere_like());
}

TEST(MeshTopology, FinsAreNonManifoldEdges) {
  auto t = generated("non-manifold-ply");
  EXPECT_EQ(t.non_manifold_edges, 3);
  EXPECT_FALSE(t.manifold());
}

// Two tetrahedra sharing one vertex: edge-manifold, but that vertex has two fans.
TEST(MeshTopology, BowtieVertex) {
  gv::MeshArrays mesh;
  mesh.V = Eigen::MatrixX3d::Zero(8, 3);
  mesh.F.resize(8, 3);
  mesh.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6;
  auto t = gv::mesh_topology(mesh);
  EXPECT_EQ(t.non_manifold_edges, 0);
  EXPECT_EQ(t.non_manifold_vertices, 1);
  EXPECT_EQ(t.isolated_vertices, 1);
  EXPECT_EQ(t.components, 1);
}

TEST(MeshTopology, OpenMeshMeshAgreesWithFaceList) {
  gv::Mesh mesh;
  std::vector<gv::Mesh::VertexHandle> v;
  for (int i = 0; i < 4; ++i) v.push_back(mesh.add_vertex(gv::Mesh::Point(i, i * i, 0)));
  mesh.add_face(v[0], v[1], v[2]);
  mesh.add_face(v[0], v[2], v[3]);
  auto t = gv::mesh_topology(mesh);
  EXPECT_EQ(t.boundary_loops, 1);
  EXPECT_EQ(t.euler, 1);
  EXPECT_EQ(t.genus, 0);
}

TEST(MeshTopology, SharedMeshesAreClosedGenusZero) {
  std::string data = std::string(GV_SOURCE_DIR) + "/../shared/data/meshes/";
  if (!fs::exists(data)) GTEST_SKIP() << "no " << data << " (../shared/data is not here)";
  for (const char* name : {"spot_triangulated.obj", "bunny_closed_stanford.obj", "person_mc_h10mm.obj",
                           "person_mc_h7p5mm.obj"}) {
    auto t = gv::mesh_topology(gv::read_mesh(data + name));
    EXPECT_TRUE(t.sphere_like()) << name << ": genus " << t.genus << ", " << t.boundary_loops << " loops, "
                                 << t.components << " components";
    EXPECT_EQ(t.euler, 2) << name;
  }
}
