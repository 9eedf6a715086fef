#include "libshared/mesh_arrays.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gv {
namespace {

void copy_property(const Mesh& mesh, const char* name, const std::vector<Mesh::VertexHandle>& kept, Eigen::MatrixX3d& out) {
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> handle;
  if (!mesh.get_property_handle(handle, name)) return;
  out.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const auto& x = mesh.property(handle, kept[i]);
    out.row(static_cast<Eigen::Index>(i)) << x[0], x[1], x[2];
  }
}

void attach_property(Mesh& mesh, const char* name, const Eigen::MatrixX3d& values) {
  if (values.rows() == 0) return;
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> handle;
  if (!mesh.get_property_handle(handle, name)) mesh.add_property(handle, name);
  mesh.property(handle).set_persistent(true);
  for (auto v : mesh.vertices()) {
    const auto x = values.row(v.idx());
    mesh.property(handle, v) = OpenMesh::Vec3d(x[0], x[1], x[2]);
  }
}

unsigned char byte(float x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255)); }

} // namespace

MeshArrays mesh_arrays(const Mesh& mesh) {
  // The skipping ranges leave deleted elements out (a decimation without garbage collection).
  std::vector<int> index(mesh.n_vertices(), -1);
  std::vector<Mesh::VertexHandle> kept;
  kept.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    index[static_cast<std::size_t>(v.idx())] = static_cast<int>(kept.size());
    kept.push_back(v);
  }
  MeshArrays out;
  const auto n = static_cast<Eigen::Index>(kept.size());
  out.V.resize(n, 3);
  out.N.resize(n, 3);
  out.C.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto v = kept[static_cast<std::size_t>(i)];
    const auto& p = mesh.point(v);
    out.V.row(i) << p[0], p[1], p[2];
    const auto& q = mesh.normal(v);
    out.N.row(i) << q[0], q[1], q[2];
    const auto& c = mesh.color(v);
    out.C.row(i) << c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f;
  }
  copy_property(mesh, kSphereProperty, kept, out.S);
  copy_property(mesh, kMaterialProperty, kept, out.M);
  std::vector<Mesh::FaceHandle> faces(mesh.faces().begin(), mesh.faces().end());
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    int k = 0;
    for (auto v : mesh.fv_ccw_range(faces[f])) out.F(static_cast<Eigen::Index>(f), k++) = index[static_cast<std::size_t>(v.idx())];
  }
  return out;
}

Mesh mesh_from_arrays(const MeshArrays& a, bool* refused) {
  Mesh mesh;
  mesh.reserve(static_cast<std::size_t>(a.V.rows()), static_cast<std::size_t>(a.F.rows()) * 3 / 2,
               static_cast<std::size_t>(a.F.rows()));
  for (Eigen::Index v = 0; v < a.V.rows(); ++v) mesh.add_vertex(Mesh::Point(a.V(v, 0), a.V(v, 1), a.V(v, 2)));
  if (refused) *refused = false;
  for (Eigen::Index f = 0; f < a.F.rows(); ++f) {
    auto face = mesh.add_face(Mesh::VertexHandle(a.F(f, 0)), Mesh::VertexHandle(a.F(f, 1)), Mesh::VertexHandle(a.F(f, 2)));
    if (!face.is_valid() && refused) *refused = true;
  }
  if (a.N.rows() > 0) {
    for (auto v : mesh.vertices()) mesh.set_normal(v, Mesh::Normal(a.N(v.idx(), 0), a.N(v.idx(), 1), a.N(v.idx(), 2)));
    mesh.update_face_normals();
  } else {
    mesh.update_normals();
  }
  if (a.C.rows() > 0)
    for (auto v : mesh.vertices())
      mesh.set_color(v, Mesh::Color(byte(a.C(v.idx(), 0)), byte(a.C(v.idx(), 1)), byte(a.C(v.idx(), 2))));
  attach_property(mesh, kSphereProperty, a.S);
  attach_property(mesh, kMaterialProperty, a.M);
  return mesh;
}

} // namespace gv
