#include "tools/gv-synth/marching_tetrahedra.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace gv::synth {

namespace {

// The six tetrahedra of a cube, as corner numbers (bit 0 = x, bit 1 = y, bit 2 = z): each is a path
// 0 → 7 that steps along the axes in one of the six orders.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = {{
    {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7},
}};

} // namespace

Mesh marching_tetrahedra(const Grid& grid, const std::function<double(const Eigen::Vector3d&)>& f) {
  const long nx = grid.nx, ny = grid.ny, nz = grid.nz;
  auto index = [&](long i, long j, long k) { return (k * ny + j) * nx + i; };
  std::vector<double> value(static_cast<std::size_t>(nx * ny * nz));
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        double v = f(grid.point(int(i), int(j), int(k)));
        // A sample exactly on the level set would pinch the surface to a point: nudge it outside.
        value[index(i, j, k)] = v == 0 ? 1e-12 : v;
      }

  Mesh mesh;
  std::unordered_map<std::uint64_t, Mesh::VertexHandle> edge_vertex;
  auto vertex_on = [&](long a, long b, const Eigen::Vector3d& pa, const Eigen::Vector3d& pb) -> Mesh::VertexHandle {
    std::uint64_t key = std::uint64_t(a) << 32 | std::uint64_t(b);
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    double t = value[a] / (value[a] - value[b]);
    // Keep vertices off the grid points, where they would make zero-area triangles.
    t = std::clamp(t, 0.02, 0.98);
    Eigen::Vector3d p = pa + t * (pb - pa);
    auto vh = mesh.add_vertex(Mesh::Point(p.x(), p.y(), p.z()));
    edge_vertex.emplace(key, vh);
    return vh;
  };
  // Both orientations of an edge must find the same vertex, so create it through the ordered pair.
  auto edge = [&](long a, long b, const Eigen::Vector3d& pa, const Eigen::Vector3d& pb) -> Mesh::VertexHandle {
    return a < b ? vertex_on(a, b, pa, pb) : vertex_on(b, a, pb, pa);
  };

  for (long k = 0; k + 1 < nz; ++k)
    for (long j = 0; j + 1 < ny; ++j)
      for (long i = 0; i + 1 < nx; ++i) {
        std::array<long, 8> corner;
        std::array<Eigen::Vector3d, 8> position;
        bool inside = false, outside = false;
        for (int c = 0; c < 8; ++c) {
          long ci = i + (c & 1), cj = j + (c >> 1 & 1), ck = k + (c >> 2 & 1);
          corner[c] = index(ci, cj, ck);
          position[c] = grid.point(int(ci), int(cj), int(ck));
          (value[corner[c]] < 0 ? inside : outside) = true;
        }
        if (!inside || !outside) continue;
        for (const auto& tet : kTetrahedra) {
          std::array<int, 4> in, out;
          int n_in = 0, n_out = 0;
          for (int c : tet) (value[corner[c]] < 0 ? in[n_in++] : out[n_out++]) = c;
          if (n_in == 0 || n_out == 0) continue;
          auto cut = [&](int a, int b) { return edge(corner[a], corner[b], position[a], position[b]); };
          std::vector<std::array<Mesh::VertexHandle, 3>> triangles;
          if (n_in == 1)
            triangles.push_back({cut(in[0], out[0]), cut(in[0], out[1]), cut(in[0], out[2])});
          else if (n_in == 3)
            triangles.push_back({cut(in[0], out[0]), cut(in[1], out[0]), cut(in[2], out[0])});
          else {
            auto a = cut(in[0], out[0]), b = cut(in[0], out[1]), c = cut(in[1], out[1]), d = cut(in[1], out[0]);
            triangles.push_back({a, b, c});
            triangles.push_back({a, c, d});
          }
          // Orient each triangle so that its normal points from the inside corners to the outside ones.
          Eigen::Vector3d in_centre = Eigen::Vector3d::Zero(), out_centre = Eigen::Vector3d::Zero();
          for (int q = 0; q < n_in; ++q) in_centre += position[in[q]] / n_in;
          for (int q = 0; q < n_out; ++q) out_centre += position[out[q]] / n_out;
          for (auto& tri : triangles) {
            auto p0 = mesh.point(tri[0]), p1 = mesh.point(tri[1]), p2 = mesh.point(tri[2]);
            auto n = (p1 - p0) % (p2 - p0);
            Eigen::Vector3d normal(n[0], n[1], n[2]);
            if (normal.dot(out_centre - in_centre) < 0) std::swap(tri[1], tri[2]);
            mesh.add_face(tri[0], tri[1], tri[2]);
          }
        }
      }
  return mesh;
}

} // namespace gv::synth
