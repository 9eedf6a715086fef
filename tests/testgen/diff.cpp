// gv-testgen diff ...: inputs for gv-diff whose distances are known in advance.
//   cube OUT.ply HALF N        an axis-aligned cube of half-size HALF about the origin, each side an N×N
//                              grid of squares cut into two triangles: the distance between two such cubes
//                              is exact (HALF₂ − HALF₁ one way, √3 times that the other, at the corners)
//   offset IN OUT.ply D        every vertex moved by D along its normal (the mesh's own, or computed)
#include "tests/testgen/testgen.h"

#include "formats/mesh.h"

#include <stdexcept>

namespace gv::testgen {
namespace {

using Vec = OpenMesh::Vec3d;

Mesh cube(double half, int n) {
  Mesh mesh;
  // Each side: its outward axis and two in-plane axes ordered so that (u × v) points outwards.
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Vec normal(0, 0, 0), u(0, 0, 0), v(0, 0, 0);
      normal[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = sign;
      std::vector<Mesh::VertexHandle> grid;
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          double s = -1 + 2.0 * i / n, t = -1 + 2.0 * j / n;
          grid.push_back(mesh.add_vertex(half * (normal + s * u + t * v)));
        }
      auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j * (n + 1) + i)]; };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
          mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
  mesh.update_normals();
  return mesh;
}

int run(const std::vector<std::string>& args) {
  if (args.size() == 4 && args[0] == "cube") {
    int n = std::stoi(args[3]);
    if (n < 1 || n > 100) throw std::runtime_error("cube: N must be 1..100");
    write_mesh(cube(std::stod(args[2]), n), args[1], false);
  } else if (args.size() == 4 && args[0] == "offset") {
    MeshContents contents;
    Mesh mesh = read_mesh(args[1], &contents);
    if (!contents.normals) mesh.update_normals();
    double d = std::stod(args[3]);
    for (auto v : mesh.vertices()) mesh.set_point(v, mesh.point(v) + d * mesh.normal(v));
    write_mesh(mesh, args[2], contents.colours);
  } else {
    throw std::runtime_error("usage: gv-testgen diff cube OUT.ply HALF N | offset IN OUT.ply D");
  }
  return 0;
}

GV_TESTGEN("diff", "cube OUT.ply HALF N | offset IN OUT.ply D", run);

} // namespace
} // namespace gv::testgen
