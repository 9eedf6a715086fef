// gv-testgen mesh KIND OUT.ply [--level N]: surfaces of known topology (an icosphere of genus 0, a torus
// of genus 1, an open cylinder with two boundary loops, two disjoint spheres, a tetrahedron with three
// fins, which has three non-manifold edges) and broken PLY files for the readers' failure paths.
#include "tests/testgen/testgen.h"

#include "formats/mesh.h"
#include "libshared/error.h"

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <stdexcept>

namespace gv::testgen {

UnitIcosphere unit_icosphere(int level) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<OpenMesh::Vec3d> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : points) p.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      points.push_back((points[a] + points[b]).normalized());
      return midpoints[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (auto [a, b, c] : faces) {
      int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    faces = finer;
  }
  return {std::move(points), std::move(faces)};
}

namespace {

using Vec = OpenMesh::Vec3d;

// An icosahedron split `level` times 1-to-4, projected onto the sphere; the "sphere" property holds each
// vertex's unit direction, so that the file carries a spherical embedding as gv-sphmap's would.
Mesh icosphere(int level, Vec centre, double radius) {
  const auto [points, faces] = unit_icosphere(level);
  Mesh mesh;
  OpenMesh::VPropHandleT<Vec> sphere;
  mesh.add_property(sphere, kSphereProperty);
  mesh.property(sphere).set_persistent(true);
  for (auto& p : points) {
    auto v = mesh.add_vertex(centre + p * radius);
    mesh.property(sphere, v) = p;
    mesh.set_color(v, Mesh::Color(static_cast<unsigned char>(127.5 + 127.5 * p[0]),
                                  static_cast<unsigned char>(127.5 + 127.5 * p[1]),
                                  static_cast<unsigned char>(127.5 + 127.5 * p[2])));
  }
  for (auto [a, b, c] : faces)
    mesh.add_face(Mesh::VertexHandle(a), Mesh::VertexHandle(b), Mesh::VertexHandle(c));
  mesh.update_normals();
  return mesh;
}

// A u×v grid wrapped around the z axis: closed in u always, closed in v for the torus.
Mesh tube(int nu, int nv, bool torus) {
  const double pi = std::numbers::pi;
  Mesh mesh;
  int rows = torus ? nv : nv + 1;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < nu; ++i) {
      double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      Vec p = torus ? Vec((1 + 0.3 * std::cos(v)) * std::cos(u), (1 + 0.3 * std::cos(v)) * std::sin(u), 0.3 * std::sin(v))
                    : Vec(0.5 * std::cos(u), 0.5 * std::sin(u), static_cast<double>(j) / nv);
      mesh.add_vertex(p);
    }
  auto id = [&](int i, int j) { return Mesh::VertexHandle((j % rows) * nu + i % nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      mesh.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      mesh.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  mesh.update_normals();
  return mesh;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path + ": cannot write");
}

// A closed tetrahedron with a fin on three of its edges: each of those edges has three faces.
const char* kNonManifoldPly = "ply\nformat ascii 1.0\nelement vertex 7\nproperty double x\nproperty double y\n"
                              "property double z\nelement face 7\nproperty list uchar int vertex_indices\n"
                              "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 -1\n-1 1 1\n1 -1 1\n"
                              "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 1 4\n3 0 2 5\n3 1 3 6\n";

const char* kBadIndexPly = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                           "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
                           "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99\n";

const char* kNanPly = "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                      "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
                      "end_header\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n";

int run(const std::vector<std::string>& args) {
  if (args.size() != 2 && !(args.size() == 4 && args[2] == "--level"))
    throw std::runtime_error("usage: gv-testgen mesh KIND OUT.ply [--level N]");
  const std::string& kind = args[0];
  const std::string& out = args[1];
  int level = args.size() == 4 ? std::stoi(args[3]) : 2;
  if (level < 0 || level > 7) throw std::runtime_error("--level must be 0..7");
  if (kind == "sphere") write_mesh(icosphere(level, Vec(0, 0, 0), 1), out);
  else if (kind == "torus") write_mesh(tube(24, 12, true), out, false);
  else if (kind == "open-cylinder") write_mesh(tube(16, 4, false), out, false);
  else if (kind == "two-spheres") {
    Mesh mesh = icosphere(level, Vec(-1.5, 0, 0), 1);
    Mesh other = icosphere(level, Vec(1.5, 0, 0), 1);
    int offset = static_cast<int>(mesh.n_vertices());
    OpenMesh::VPropHandleT<Vec> s1, s2;
    mesh.get_property_handle(s1, kSphereProperty);
    other.get_property_handle(s2, kSphereProperty);
    for (auto v : other.vertices()) {
      auto w = mesh.add_vertex(other.point(v));
      mesh.set_color(w, other.color(v));
      mesh.property(s1, w) = other.property(s2, v);
    }
    for (auto f : other.faces()) {
      std::vector<Mesh::VertexHandle> ids;
      for (auto v : other.fv_ccw_range(f)) ids.push_back(Mesh::VertexHandle(v.idx() + offset));
      mesh.add_face(ids);
    }
    mesh.update_normals();
    write_mesh(mesh, out);
  } else if (kind == "non-manifold-ply") write_text(out, kNonManifoldPly);
  else if (kind == "truncated-ply") {
    write_mesh(icosphere(level, Vec(0, 0, 0), 1), out);
    std::ifstream in(out, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write_text(out, bytes.substr(0, bytes.size() - bytes.size() / 4));
  } else if (kind == "bad-index-ply") write_text(out, kBadIndexPly);
  else if (kind == "nan-ply") write_text(out, kNanPly);
  else if (kind == "not-a-ply") write_text(out, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  else throw std::runtime_error("unknown mesh kind '" + kind + "'");
  return 0;
}

GV_TESTGEN("mesh",
           "sphere|torus|open-cylinder|two-spheres|non-manifold-ply|truncated-ply|bad-index-ply|nan-ply|"
           "not-a-ply OUT.ply [--level N]",
           run);

} // namespace
} // namespace gv::testgen
