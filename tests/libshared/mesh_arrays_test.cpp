#include "libshared/mesh_arrays.h"

#include <gtest/gtest.h>

namespace {

// A tetrahedron, counter-clockwise from outside, with colours and both named properties.
gv::Mesh tetrahedron() {
  gv::Mesh mesh;
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<gv::Mesh::VertexHandle> v;
  for (const auto& x : p) v.push_back(mesh.add_vertex(gv::Mesh::Point(x[0], x[1], x[2])));
  mesh.add_face(v[0], v[2], v[1]);
  mesh.add_face(v[0], v[1], v[3]);
  mesh.add_face(v[0], v[3], v[2]);
  mesh.add_face(v[1], v[2], v[3]);
  mesh.update_normals();
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> sphere, material;
  mesh.add_property(sphere, gv::kSphereProperty);
  mesh.add_property(material, gv::kMaterialProperty);
  for (auto h : mesh.vertices()) {
    mesh.set_color(h, gv::Mesh::Color(static_cast<unsigned char>(10 * h.idx()), 255, static_cast<unsigned char>(h.idx())));
    mesh.property(sphere, h) = (mesh.point(h) - OpenMesh::Vec3d(0.25, 0.25, 0.25)).normalized();
    mesh.property(material, h) = 2 * mesh.point(h);
  }
  return mesh;
}

TEST(MeshArrays, HoldsEveryAttributeInTheMeshsOrder) {
  const gv::Mesh mesh = tetrahedron();
  const gv::MeshArrays a = gv::mesh_arrays(mesh);
  ASSERT_EQ(a.V.rows(), 4);
  ASSERT_EQ(a.F.rows(), 4);
  ASSERT_EQ(a.N.rows(), 4);
  ASSERT_EQ(a.C.rows(), 4);
  ASSERT_EQ(a.S.rows(), 4);
  ASSERT_EQ(a.M.rows(), 4);
  EXPECT_EQ(a.F.row(0), Eigen::RowVector3i(0, 2, 1));
  EXPECT_EQ(a.F.row(3), Eigen::RowVector3i(1, 2, 3));
  EXPECT_FLOAT_EQ(a.C(2, 0), 20 / 255.0f);
  EXPECT_DOUBLE_EQ(a.M(1, 0), 2.0);
  EXPECT_NEAR(a.S.row(3).norm(), 1.0, 1e-12);
}

TEST(MeshArrays, WithoutPropertiesTheirArraysAreEmpty) {
  gv::Mesh mesh;
  auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({1, 0, 0}), c = mesh.add_vertex({0, 1, 0});
  mesh.add_face(a, b, c);
  const gv::MeshArrays arrays = gv::mesh_arrays(mesh);
  EXPECT_EQ(arrays.V.rows(), 3);
  EXPECT_EQ(arrays.S.rows(), 0);
  EXPECT_EQ(arrays.M.rows(), 0);
}

TEST(MeshArrays, RoundTripsThroughTheMesh) {
  const gv::MeshArrays a = gv::mesh_arrays(tetrahedron());
  bool refused = true;
  const gv::MeshArrays b = gv::mesh_arrays(gv::mesh_from_arrays(a, &refused));
  EXPECT_FALSE(refused);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(a.N, b.N);
  EXPECT_EQ(a.C, b.C);
  EXPECT_EQ(a.S, b.S);
  EXPECT_EQ(a.M, b.M);
}

TEST(MeshArrays, LeavesDeletedElementsOut) {
  gv::Mesh mesh = tetrahedron();
  mesh.delete_vertex(gv::Mesh::VertexHandle(3));
  const gv::MeshArrays a = gv::mesh_arrays(mesh);
  EXPECT_EQ(a.V.rows(), 3);
  ASSERT_EQ(a.F.rows(), 1);
  EXPECT_EQ(a.F.row(0), Eigen::RowVector3i(0, 2, 1));
  EXPECT_EQ(a.S.rows(), 3);
}

TEST(MeshArrays, ComputesNormalsWhenNoneAreGiven) {
  gv::MeshArrays a = gv::mesh_arrays(tetrahedron());
  const Eigen::MatrixX3d given = a.N;
  a.N.resize(0, 3);
  const gv::MeshArrays b = gv::mesh_arrays(gv::mesh_from_arrays(a));
  EXPECT_TRUE(b.N.isApprox(given, 1e-12));
}

TEST(MeshArrays, SaysWhenOpenMeshRefusesAFace) {
  gv::MeshArrays a;
  a.V = Eigen::MatrixX3d::Random(5, 3);
  a.F.resize(3, 3);
  a.F << 0, 1, 2, 0, 1, 3, 0, 1, 4; // edge 0–1 in three faces
  bool refused = false;
  const gv::Mesh mesh = gv::mesh_from_arrays(a, &refused);
  EXPECT_TRUE(refused);
  EXPECT_EQ(mesh.n_faces(), 1u);
}

} // namespace
