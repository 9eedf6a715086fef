#include "tools/gv-mc/marching_cubes.h"

#include "libshared/parallel_for.h"

#include <algorithm>
#include <unordered_map>

namespace gv {
namespace {

// Corner i of a cube is at offset (i & 1, i >> 1 & 1, i >> 2 & 1).
Eigen::Vector3i corner_offset(int i) { return {i & 1, (i >> 1) & 1, (i >> 2) & 1}; }

// Edge e joins corners kEdge[e][0] and kEdge[e][1], which differ along axis kEdge[e][2].
struct CubeEdge {
  int a, b, axis;
};
constexpr std::array<CubeEdge, 12> kEdges = {{{0, 1, 0}, {2, 3, 0}, {4, 5, 0}, {6, 7, 0},
                                              {0, 2, 1}, {1, 3, 1}, {4, 6, 1}, {5, 7, 1},
                                              {0, 4, 2}, {1, 5, 2}, {2, 6, 2}, {3, 7, 2}}};

int edge_between(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kEdges[e].a == a && kEdges[e].b == b) || (kEdges[e].a == b && kEdges[e].b == a)) return e;
  return -1;
}

// The 6 faces, each as its 4 corners in counter-clockwise order seen from outside the cube.
std::array<std::array<int, 4>, 6> cube_faces() {
  std::array<std::array<int, 4>, 6> faces{};
  int f = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](int du, int dv) { return (side << axis) | (du << u) | (dv << v); };
      // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
      std::array<int, 4> ring = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
      if (side == 0) std::reverse(ring.begin(), ring.end());
      faces[f++] = ring;
    }
  return faces;
}

// Whether two cube edges lie on a common cube face.
bool share_face(int e, int f) {
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == kEdges[e].axis || axis == kEdges[f].axis) continue;
    int side_e = (kEdges[e].a >> axis) & 1, side_f = (kEdges[f].a >> axis) & 1;
    if (side_e == side_f) return true;
  }
  return false;
}

// A case's triangles name vertices by slot: 0..11 a cube edge, 12 + j the centre of loop j.
struct Case {
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::vector<int>> centred_loops; // the edges of each loop that needed a centre vertex
};
using CaseTable = std::array<Case, 256>;

// Triangulates a loop with diagonals inside the cube only: a diagonal between two edges of one face
// could coincide with the neighbouring cube's and make that edge non-manifold. Ears are cut while such
// a diagonal exists; what is left is fanned around a centre vertex.
void triangulate_loop(std::vector<int> loop, Case& out) {
  while (loop.size() > 3) {
    std::size_t n = loop.size(), ear = n;
    for (std::size_t i = 0; i < n && ear == n; ++i)
      if (!share_face(loop[(i + n - 1) % n], loop[(i + 1) % n])) ear = i;
    if (ear == n) break;
    out.triangles.push_back({loop[(ear + n - 1) % n], loop[ear], loop[(ear + 1) % n]});
    loop.erase(loop.begin() + static_cast<long>(ear));
  }
  if (loop.size() == 3) {
    out.triangles.push_back({loop[0], loop[1], loop[2]});
    return;
  }
  int centre = 12 + static_cast<int>(out.centred_loops.size());
  for (std::size_t i = 0; i < loop.size(); ++i) out.triangles.push_back({loop[i], loop[(i + 1) % loop.size()], centre});
  out.centred_loops.push_back(loop);
}

CaseTable make_case_table() {
  const auto faces = cube_faces();
  CaseTable table;
  for (int c = 0; c < 256; ++c) {
    auto inside = [&](int corner) { return (c >> corner) & 1; };
    // On each face, a directed segment per run of inside corners, from the edge where the walk around
    // the face enters the run to the edge where it leaves. Each crossed cube edge is entered on one of
    // its two faces and left on the other, so the segments chain into closed loops.
    std::array<int, 12> next;
    next.fill(-1);
    for (const auto& ring : faces)
      for (int k = 0; k < 4; ++k) {
        int here = ring[k], before = ring[(k + 3) % 4];
        if (!inside(here) || inside(before)) continue; // not the start of a run
        int end = k;
        while (inside(ring[(end + 1) % 4])) end = (end + 1) % 4;
        next[edge_between(before, here)] = edge_between(ring[end], ring[(end + 1) % 4]);
      }
    std::array<bool, 12> used{};
    for (int start = 0; start < 12; ++start) {
      if (next[start] < 0 || used[start]) continue;
      std::vector<int> loop;
      for (int e = start; !used[e]; e = next[e]) {
        used[e] = true;
        loop.push_back(e);
      }
      triangulate_loop(loop, table[c]);
    }
  }
  return table;
}

const CaseTable& case_table() {
  static const CaseTable table = make_case_table();
  return table;
}

} // namespace

TriangleSoup marching_cubes(const VoxelGrid& grid, float iso) {
  const CaseTable& table = case_table();
  const Eigen::Vector3i& d = grid.dims;
  auto value = [&](int x, int y, int z) -> float {
    if (x < 0 || y < 0 || z < 0 || x >= d.x() || y >= d.y() || z >= d.z()) return 0.0f;
    return grid.value[grid.index(x, y, z)];
  };
  // Cubes span voxel centres; one cube more on every side closes the surface at the grid's edge.
  // A vertex is named by a key: a grid edge by its lower voxel (shifted by one) and its axis (0..2), a
  // loop's centre by its cube's lowest voxel and 3 + the loop's number.
  const long nx = d.x() + 2, ny = d.y() + 2;
  auto key_of = [&](const Eigen::Vector3i& v, int slot) {
    return ((static_cast<long>(v.z() + 1) * ny + (v.y() + 1)) * nx + (v.x() + 1)) * 16 + slot;
  };
  auto edge_key = [&](const Eigen::Vector3i& cube, int e) {
    return key_of(cube + corner_offset(kEdges[e].a), kEdges[e].axis);
  };
  // Slabs of cubes are triangulated in parallel; their triangles name vertices by edge key, and the
  // keys are numbered afterwards in slab order, so the output does not depend on the thread count.
  const int slabs_z = d.z() + 1;
  std::vector<std::vector<std::array<long, 3>>> slab_triangles(slabs_z + 1);
  parallel_for(static_cast<std::size_t>(slabs_z + 1), [&](std::size_t s) {
    int z = static_cast<int>(s) - 1;
    auto& out = slab_triangles[s];
    for (int y = -1; y < d.y(); ++y)
      for (int x = -1; x < d.x(); ++x) {
        int c = 0;
        for (int i = 0; i < 8; ++i) {
          Eigen::Vector3i p = Eigen::Vector3i(x, y, z) + corner_offset(i);
          c |= (value(p.x(), p.y(), p.z()) > iso) << i;
        }
        const Eigen::Vector3i cube(x, y, z);
        for (const auto& tri : table[c].triangles) {
          std::array<long, 3> keys;
          for (int k = 0; k < 3; ++k)
            keys[k] = tri[k] < 12 ? edge_key(cube, tri[k]) : key_of(cube, 3 + tri[k] - 12);
          out.push_back(keys);
        }
      }
  });

  auto voxel_of = [&](long key) {
    key /= 16;
    return Eigen::Vector3i(static_cast<int>(key % nx) - 1, static_cast<int>((key / nx) % ny) - 1,
                           static_cast<int>(key / (nx * ny)) - 1);
  };
  // Where the iso value crosses a grid edge, kept 1% inside it so that no triangle collapses.
  auto edge_position = [&](const Eigen::Vector3i& a, int axis) {
    Eigen::Vector3i b = a;
    b[axis] += 1;
    float va = value(a.x(), a.y(), a.z()), vb = value(b.x(), b.y(), b.z());
    double s = std::clamp(static_cast<double>(iso - va) / (vb - va), 0.01, 0.99);
    return Eigen::Vector3d(grid.origin + grid.voxel * (a.cast<double>() + s * (b - a).cast<double>()));
  };
  auto position = [&](long key) -> Eigen::Vector3d {
    int slot = static_cast<int>(key % 16);
    Eigen::Vector3i a = voxel_of(key);
    if (slot < 3) return edge_position(a, slot);
    int c = 0;
    for (int i = 0; i < 8; ++i) {
      Eigen::Vector3i p = a + corner_offset(i);
      c |= (value(p.x(), p.y(), p.z()) > iso) << i;
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const auto& loop = table[c].centred_loops[slot - 3];
    for (int e : loop) sum += edge_position(a + corner_offset(kEdges[e].a), kEdges[e].axis);
    return sum / static_cast<double>(loop.size());
  };

  TriangleSoup soup;
  std::unordered_map<long, int> vertex_of;
  for (const auto& slab : slab_triangles)
    for (const auto& keys : slab) {
      std::array<int, 3> t;
      for (int k = 0; k < 3; ++k) {
        auto [it, fresh] = vertex_of.try_emplace(keys[k], static_cast<int>(soup.vertices.size()));
        if (fresh) soup.vertices.push_back(position(keys[k]));
        t[k] = it->second;
      }
      soup.triangles.push_back(t);
    }
  return soup;
}

} // namespace gv
