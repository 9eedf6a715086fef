#include "tools/gv-mc/marching_cubes.h"

#include "libshared/parallel_for.h"

#include <algorithm>
#include <cstdint>
#include <memory>

namespace gv {
namespace {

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

// The case table flattened for the inner loops: per case the vertices its cube owns (on the edges
// that leave its lowest corner towards +x, +y, +z, then its loop centres) and its triangles.
struct FlatCases {
  std::array<std::uint8_t, 256> owned{}, centres{}, triangles{};
  std::array<std::uint16_t, 257> first{}; // triangles of case c: slot[3·first[c] …]
  std::vector<std::int8_t> slot;
};

const FlatCases& flat_cases() {
  static const FlatCases flat = [] {
    const CaseTable& table = case_table();
    FlatCases f;
    for (int c = 0; c < 256; ++c) {
      const int b0 = c & 1;
      f.centres[c] = static_cast<std::uint8_t>(table[c].centred_loops.size());
      f.owned[c] = static_cast<std::uint8_t>((b0 != ((c >> 1) & 1)) + (b0 != ((c >> 2) & 1)) +
                                             (b0 != ((c >> 4) & 1)) + f.centres[c]);
      f.triangles[c] = static_cast<std::uint8_t>(table[c].triangles.size());
      f.first[c + 1] = static_cast<std::uint16_t>(f.first[c] + f.triangles[c]);
      for (const auto& t : table[c].triangles)
        for (int k : t) f.slot.push_back(static_cast<std::int8_t>(k));
    }
    return f;
  }();
  return flat;
}

} // namespace

TriangleSoup marching_cubes(const VoxelGrid& grid, float iso) {
  const CaseTable& table = case_table();
  const FlatCases& flat = flat_cases();
  // The grid with one empty voxel more on every side, which closes the surface at the grid's edge:
  // padded voxel p = (z·sy + y)·sx + x is grid voxel (x − 1, y − 1, z − 1), and the cube whose lowest
  // corner is p spans p … p + sxy + sx + 1. Only whether a voxel is inside is copied; values are read
  // where an edge is crossed.
  const Eigen::Vector3i& d = grid.dims;
  const long sx = d.x() + 2, sy = d.y() + 2, sz = d.z() + 2, sxy = sx * sy;
  std::vector<std::uint8_t> inside(static_cast<std::size_t>(sxy * sz), 0);
  // Per padded row (y, z), the first and one past the last voxel inside: most of a person's box is
  // empty, and the cubes of a row need looking at only where one of their four rows has voxels inside
  // (the trimming of Schroeder, Maynard & Geveci's flying edges).
  std::vector<int> row_begin(static_cast<std::size_t>(sy * sz), 0), row_end(row_begin.size(), 0);
  parallel_for(static_cast<std::size_t>(d.z()), [&](std::size_t z) {
    for (int y = 0; y < d.y(); ++y) {
      const float* row = &grid.value[grid.index(0, y, static_cast<int>(z))];
      const long r = static_cast<long>(z + 1) * sy + y + 1;
      std::uint8_t* out = &inside[r * sx + 1];
      int begin = -1, end = -1;
      for (int x = 0; x < d.x(); ++x) {
        const bool in = row[x] > iso;
        out[x] = in;
        if (in) end = x + 2, begin = begin < 0 ? x + 1 : begin;
      }
      if (begin >= 0) row_begin[r] = begin, row_end[r] = end;
    }
  });
  // The cubes of cube row (y, z) that may be crossed: [begin, end).
  auto cube_range = [&](long y, long z, long& begin, long& end) {
    begin = sx, end = 0;
    for (long r : {z * sy + y, z * sy + y + 1, (z + 1) * sy + y, (z + 1) * sy + y + 1})
      if (row_end[r] > row_begin[r]) begin = std::min<long>(begin, row_begin[r] - 1), end = std::max<long>(end, row_end[r]);
  };
  std::array<long, 8> corner;
  for (int i = 0; i < 8; ++i) corner[i] = (i & 1) + ((i >> 1) & 1) * sx + ((i >> 2) & 1) * sxy;
  // Where in edge_vertex the vertex of each cube edge is, relative to 3·p.
  std::array<long, 12> edge_slot;
  for (int e = 0; e < 12; ++e) edge_slot[e] = 3 * corner[kEdges[e].a] + kEdges[e].axis;

  // Layer z's cubes own their triangles and the vertices they own by their case, numbered in scan
  // order. Counting first, then filling at offsets from the layers' prefix sums, makes the output the
  // same whatever the thread count, without a map from edges to vertices.
  std::vector<std::uint8_t> cube_case(inside.size());
  std::vector<long> layer_vertices(static_cast<std::size_t>(sz), 0), layer_triangles(layer_vertices.size(), 0);
  parallel_for(static_cast<std::size_t>(sz - 1), [&](std::size_t layer) {
    const long z = static_cast<long>(layer);
    long vertices = 0, triangles = 0;
    for (long y = 0; y < sy - 1; ++y) {
      long begin, end;
      cube_range(y, z, begin, end);
      const long row = (z * sy + y) * sx;
      const std::uint8_t *r0 = &inside[row], *r1 = r0 + sx, *r2 = r0 + sxy, *r3 = r2 + sx;
      // The case of a cube from the inside bits of its two columns of four corners.
      auto column = [&](long x) { return r0[x] | r1[x] << 2 | r2[x] << 4 | r3[x] << 6; };
      int low = begin < end ? column(begin) : 0;
      for (long x = begin; x < end; ++x) {
        const int high = column(x + 1), c = low | high << 1;
        low = high;
        cube_case[row + x] = static_cast<std::uint8_t>(c);
        vertices += flat.owned[c];
        triangles += flat.triangles[c];
      }
    }
    layer_vertices[layer + 1] = vertices;
    layer_triangles[layer + 1] = triangles;
  });
  for (std::size_t z = 1; z < layer_vertices.size(); ++z) {
    layer_vertices[z] += layer_vertices[z - 1];
    layer_triangles[z] += layer_triangles[z - 1];
  }

  TriangleSoup soup;
  soup.vertices.resize(static_cast<std::size_t>(layer_vertices.back()));
  soup.triangles.resize(static_cast<std::size_t>(layer_triangles.back()));
  // Vertex numbers by padded voxel and axis (3·p + axis), then by cube for loop centres; only the
  // entries of crossed edges and of cubes with centres are ever written or read.
  std::unique_ptr<int[]> edge_vertex(new int[static_cast<std::size_t>(3 * sxy * sz)]);
  std::unique_ptr<int[]> centre_vertex(new int[static_cast<std::size_t>(sxy * sz)]);
  auto value = [&](long x, long y, long z) {
    if (x < 1 || y < 1 || z < 1 || x > d.x() || y > d.y() || z > d.z()) return 0.0f;
    return grid.value[grid.index(static_cast<int>(x - 1), static_cast<int>(y - 1), static_cast<int>(z - 1))];
  };
  // Where the iso value crosses the edge from padded voxel (x, y, z) along axis, kept 1% inside it so
  // that no triangle collapses.
  auto edge_position = [&](long x, long y, long z, int axis) {
    const Eigen::Vector3d a(static_cast<double>(x), static_cast<double>(y), static_cast<double>(z));
    const float va = value(x, y, z);
    const float vb = value(x + (axis == 0), y + (axis == 1), z + (axis == 2));
    const double s = std::clamp(static_cast<double>(iso - va) / (vb - va), 0.01, 0.99);
    Eigen::Vector3d v = a - Eigen::Vector3d::Ones();
    v[axis] += s;
    return Eigen::Vector3d(grid.origin + grid.voxel * v);
  };
  // Calls f(x, y, p) for layer z's cubes that may be crossed, in scan order; p is the cube's padded voxel.
  auto for_each_cube = [&](long z, auto&& f) {
    for (long y = 0; y < sy - 1; ++y) {
      long begin, end;
      cube_range(y, z, begin, end);
      const long row = (z * sy + y) * sx;
      for (long x = begin; x < end; ++x) f(x, y, row + x);
    }
  };
  parallel_for(static_cast<std::size_t>(sz - 1), [&](std::size_t layer) {
    const long z = static_cast<long>(layer);
    int next = static_cast<int>(layer_vertices[layer]);
    for_each_cube(z, [&](long x, long y, long p) {
      const int c = cube_case[p];
      if (flat.owned[c] == 0) return;
      for (int axis = 0; axis < 3; ++axis)
        if ((c & 1) != ((c >> (1 << axis)) & 1)) {
          soup.vertices[next] = edge_position(x, y, z, axis);
          edge_vertex[3 * p + axis] = next++;
        }
      if (flat.centres[c] == 0) return;
      centre_vertex[p] = next;
      for (const auto& loop : table[c].centred_loops) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int e : loop) {
          const int a = kEdges[e].a;
          sum += edge_position(x + (a & 1), y + ((a >> 1) & 1), z + ((a >> 2) & 1), kEdges[e].axis);
        }
        soup.vertices[next++] = sum / static_cast<double>(loop.size());
      }
    });
  });
  parallel_for(static_cast<std::size_t>(sz - 1), [&](std::size_t layer) {
    long next = layer_triangles[layer];
    for_each_cube(static_cast<long>(layer), [&](long, long, long p) {
      const int c = cube_case[p];
      for (int t = flat.first[c]; t < flat.first[c + 1]; ++t) {
        auto& out = soup.triangles[next++];
        for (int k = 0; k < 3; ++k) {
          const int s = flat.slot[3 * t + k];
          out[k] = s < 12 ? edge_vertex[3 * p + edge_slot[s]] : centre_vertex[p] + s - 12;
        }
      }
    });
  });
  return soup;
}

} // namespace gv
