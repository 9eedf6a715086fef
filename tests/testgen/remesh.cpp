// Inputs of gv-remesh's tests:
//   gv-testgen ellipsoid OUT.ply [N [A B C]]: an ellipsoid with axes A B C whose "sphere" property is the
//     exact spherical map (the direction the ellipsoid was made from): a rotated N×N octahedral grid on
//     the unit sphere, scaled. Colours from the direction. --folded swaps two vertices' directions.
//   gv-testgen sphere-obj MESH.obj SPHERE.obj OUT.ply: a mesh with the "sphere" property taken from a
//     reference parameterization with the same vertex order (Hoppe's *.sph_mplSphereParam.obj).
//   gv-testgen f32-ply IMAGE.f32 N OUT.ply: Hoppe's raw N×N×3 float32 geometry image as a mesh with the
//     file's triangulation, mirrored border pixels merged.
#include "tests/testgen/testgen.h"

#include "formats/mesh.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"
#include "tools/gv-remesh/remesh.h"

#include <Eigen/Geometry>

#include <fstream>
#include <stdexcept>

namespace {

using gv::Mesh;

OpenMesh::VPropHandleT<OpenMesh::Vec3d> sphere_handle(Mesh& mesh) {
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> handle;
  if (!mesh.get_property_handle(handle, gv::kSphereProperty)) mesh.add_property(handle, gv::kSphereProperty);
  mesh.property(handle).set_persistent(true);
  return handle;
}

int ellipsoid(const std::vector<std::string>& args) {
  std::vector<std::string> a = args;
  bool folded = false;
  if (!a.empty() && a.back() == "--folded") folded = true, a.pop_back();
  if (a.size() != 1 && a.size() != 2 && a.size() != 5)
    throw std::runtime_error("usage: gv-testgen ellipsoid OUT.ply [N [A B C]] [--folded]");
  int N = a.size() > 1 ? std::stoi(a[1]) : 9;
  if (N < 3 || N % 2 == 0 || N > 513) throw std::runtime_error("N must be odd, 3..513");
  Eigen::Vector3d axes(1.0, 0.6, 0.4);
  if (a.size() == 5) axes = {std::stod(a[2]), std::stod(a[3]), std::stod(a[4])};
  // Rotated so that the mesh's vertices do not fall on the pixels of any image size.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  gv::GeometryImage grid;
  grid.size = N;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) grid.position.push_back((R * gv::octahedral_direction(r, c, N)).cast<float>());
  Mesh mesh = gv::remesh::geometry_image_mesh(grid);
  auto handle = sphere_handle(mesh);
  for (auto v : mesh.vertices()) {
    Mesh::Point p = mesh.point(v);
    Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]).normalized();
    mesh.property(handle, v) = Mesh::Point(d.x(), d.y(), d.z());
    Eigen::Vector3d x = axes.cwiseProduct(d);
    mesh.set_point(v, Mesh::Point(x.x(), x.y(), x.z()));
    Eigen::Vector3d colour = (127.5 + 127.5 * d.array()).round();
    mesh.set_color(v, Mesh::Color(static_cast<unsigned char>(colour.x()), static_cast<unsigned char>(colour.y()),
                                  static_cast<unsigned char>(colour.z())));
  }
  if (folded) std::swap(mesh.property(handle, Mesh::VertexHandle(0)), mesh.property(handle, Mesh::VertexHandle(7)));
  mesh.update_normals();
  gv::write_mesh(mesh, a[0]);
  return 0;
}

int sphere_obj(const std::vector<std::string>& args) {
  if (args.size() != 3) throw std::runtime_error("usage: gv-testgen sphere-obj MESH.obj SPHERE.obj OUT.ply");
  Mesh mesh = gv::read_mesh(args[0]);
  const gv::MeshArrays sphere = gv::read_raw_mesh(args[1]);
  if (static_cast<std::size_t>(sphere.V.rows()) != mesh.n_vertices()) throw std::runtime_error(args[1] + ": vertex count differs");
  auto handle = sphere_handle(mesh);
  for (auto v : mesh.vertices()) {
    const auto p = sphere.V.row(v.idx());
    mesh.property(handle, v) = OpenMesh::Vec3d(p[0], p[1], p[2]).normalized();
  }
  gv::write_mesh(mesh, args[2], false);
  return 0;
}

int f32_ply(const std::vector<std::string>& args) {
  if (args.size() != 3) throw std::runtime_error("usage: gv-testgen f32-ply IMAGE.f32 N OUT.ply");
  gv::GeometryImage image;
  image.size = std::stoi(args[1]);
  std::ifstream in(args[0], std::ios::binary);
  std::vector<float> raw(static_cast<std::size_t>(image.size) * image.size * 3);
  if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(float))))
    throw std::runtime_error(args[0] + ": shorter than N*N*3 floats");
  for (std::size_t i = 0; i < raw.size(); i += 3) image.position.emplace_back(raw[i], raw[i + 1], raw[i + 2]);
  gv::write_mesh(gv::remesh::geometry_image_mesh(image), args[2], false);
  return 0;
}

GV_TESTGEN("ellipsoid", "OUT.ply [N [A B C]] [--folded]", ellipsoid);
GV_TESTGEN("sphere-obj", "MESH.obj SPHERE.obj OUT.ply", sphere_obj);
GV_TESTGEN("f32-ply", "IMAGE.f32 N OUT.ply", f32_ply);

} // namespace
