#include "tools/gv-mc/marching_cubes.h"

#include "libshared/parallel_for.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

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
// that leave its lowest corner towards +x, +y, +z, then its loop centres), the number within them of
// the vertex on each of those edges, and its triangles.
struct FlatCases {
  std::array<std::uint8_t, 256> owned{}, centres{}, triangles{};
  std::array<std::array<std::uint8_t, 3>, 256> rank{}; // by axis, when that edge is crossed
  std::array<std::uint16_t, 257> first{};              // triangles of case c: slot[3·first[c] …]
  std::vector<std::int8_t> slot;
};

const FlatCases& flat_cases() {
  static const FlatCases flat = [] {
    const CaseTable& table = case_table();
    FlatCases f;
    for (int c = 0; c < 256; ++c) {
      int owned = 0;
      for (int axis = 0; axis < 3; ++axis) {
        f.rank[c][axis] = static_cast<std::uint8_t>(owned);
        owned += (c & 1) != ((c >> (1 << axis)) & 1);
      }
      f.centres[c] = static_cast<std::uint8_t>(table[c].centred_loops.size());
      f.owned[c] = static_cast<std::uint8_t>(owned + f.centres[c]);
      f.triangles[c] = static_cast<std::uint8_t>(table[c].triangles.size());
      f.first[c + 1] = static_cast<std::uint16_t>(f.first[c] + f.triangles[c]);
      for (const auto& t : table[c].triangles)
        for (int k : t) f.slot.push_back(static_cast<std::int8_t>(k));
    }
    return f;
  }();
  return flat;
}

// The cube that owns the vertex on edge e: the one whose lowest corner is the edge's first corner a, in
// the cube row of a's y and z bits (row = y bit + 2·z bit), dx further along x.
struct EdgeOwner {
  int row, dx, axis;
};
constexpr std::array<EdgeOwner, 12> edge_owners() {
  std::array<EdgeOwner, 12> owners{};
  for (int e = 0; e < 12; ++e) owners[e] = {kEdges[e].a >> 1, kEdges[e].a & 1, kEdges[e].axis};
  return owners;
}
constexpr std::array<EdgeOwner, 12> kOwners = edge_owners();

// A cube row's cubes that may be crossed, padded x in [begin, end): those between the first and the last
// voxel inside of the four voxel rows they span. Cube x's case and the number of its first vertex within
// its layer are at offset + x in the layer's lists.
struct CubeRow {
  int begin = 0, end = 0;
  long offset = 0;
};

// A layer of cubes: per cube row its range, and per cube in range its case and first vertex.
struct Layer {
  std::vector<CubeRow> rows;
  std::vector<std::uint8_t> cases;
  std::vector<int> first;
};

// The rows' ranges and the layers' lists, kept from one call to the next on the calling thread: a
// frame's mesh takes a few milliseconds, of which allocating and growing these afresh took about a
// twelfth, and a sequence of frames meshes grids of about the same size.
struct Scratch {
  std::vector<int> row_begin, row_end; // per padded voxel row, as inside_range gives them
  std::vector<float> outside;          // the values of a padding row
  std::vector<Layer> layers;
};

Scratch& scratch_space() {
  thread_local Scratch scratch;
  return scratch;
}

constexpr int kChunk = 16;

// Whether any of the kChunk values from v is above iso, compared at once by the compiler.
bool any_above(const float* v, float iso) {
  unsigned any = 0;
  for (int k = 0; k < kChunk; ++k) any |= v[k] > iso ? 1u : 0u;
  return any != 0;
}

// The padded x of the first of the n values of a row above iso and one past the last (0, 0 when none).
// Most of a person's box is empty: a row is read from both ends and its inside left unread.
std::pair<int, int> inside_range(const float* row, int n, float iso) {
  int begin = 0;
  while (begin + kChunk <= n && !any_above(row + begin, iso)) begin += kChunk;
  if (begin + kChunk > n && n >= kChunk && !any_above(row + n - kChunk, iso)) return {0, 0};
  while (begin < n && !(row[begin] > iso)) ++begin;
  if (begin == n) return {0, 0};
  int end = n;
  while (end - kChunk >= begin && !any_above(row + end - kChunk, iso)) end -= kChunk;
  while (!(row[end - 1] > iso)) --end;
  return {begin + 1, end + 1};
}

} // namespace

TriangleSoup marching_cubes(const VoxelGrid& grid, float iso) {
  const CaseTable& table = case_table();
  const FlatCases& flat = flat_cases();
  // The grid with one empty voxel more on every side, which closes the surface at the grid's edge:
  // padded voxel (x, y, z) is grid voxel (x − 1, y − 1, z − 1), and the cube whose lowest corner it is
  // spans it and (x + 1, y + 1, z + 1). The padding is never stored: a padding row reads as `outside`,
  // a padding voxel at either end of a row is left out of its comparisons.
  const Eigen::Vector3i& d = grid.dims;
  const long sx = d.x() + 2, sy = d.y() + 2, sz = d.z() + 2;
  Scratch& scratch = scratch_space();
  scratch.outside.assign(static_cast<std::size_t>(d.x()), 0.0f);
  auto values = [&](long y, long z) -> const float* { // padded row (y, z), value of padded x at [x − 1]
    if (y < 1 || z < 1 || y > d.y() || z > d.z()) return scratch.outside.data();
    return &grid.value[grid.index(0, static_cast<int>(y - 1), static_cast<int>(z - 1))];
  };
  auto at = [&](const float* row, long x) { return x >= 1 && x <= d.x() ? row[x - 1] : 0.0f; };

  // Per padded voxel row, its first and one past its last voxel inside (the trimming of Schroeder,
  // Maynard & Geveci's flying edges): the cubes of a row need looking at only where one of their four
  // rows has voxels inside.
  std::vector<int>&row_begin = scratch.row_begin, &row_end = scratch.row_end;
  row_begin.assign(static_cast<std::size_t>(sy * sz), 0);
  row_end.assign(row_begin.size(), 0);
  parallel_for(static_cast<std::size_t>(d.z()), [&](std::size_t z) {
    for (int y = 0; y < d.y(); ++y) {
      const long r = static_cast<long>(z + 1) * sy + y + 1;
      std::tie(row_begin[r], row_end[r]) = inside_range(values(y + 1, static_cast<long>(z + 1)), d.x(), iso);
    }
  });

  // Layer z's crossed cubes (neither all inside nor all outside) own their triangles and the vertices
  // they own by their case (the crossed edges that leave their lowest corner towards +x, +y, +z, then
  // their loop centres), numbered in scan order. Counting first, then filling at offsets from the layers'
  // prefix sums, makes the output the same whatever the thread count, without a map from edges to
  // vertices. Each layer keeps, per cube of its rows' ranges, its case and the number of its first vertex
  // within the layer, so that a cube finds the vertex of any of its edges in the lists of the cube row
  // that owns it, at a known x; nothing of the size of the grid is allocated. The last padded row and
  // layer hold no cubes: their ranges stay empty.
  if (scratch.layers.size() < static_cast<std::size_t>(sz)) scratch.layers.resize(static_cast<std::size_t>(sz));
  std::vector<Layer>& layers = scratch.layers;
  layers[static_cast<std::size_t>(sz - 1)].rows.assign(static_cast<std::size_t>(sy), CubeRow{});
  std::vector<long> layer_vertices(static_cast<std::size_t>(sz), 0), layer_triangles(layer_vertices.size(), 0);
  parallel_for(static_cast<std::size_t>(sz - 1), [&](std::size_t index) {
    const long z = static_cast<long>(index);
    Layer& layer = layers[index];
    layer.rows.resize(static_cast<std::size_t>(sy));
    long size = 0;
    for (long y = 0; y < sy; ++y) {
      CubeRow& row = layer.rows[y];
      row = CubeRow{};
      if (y == sy - 1) break;
      long begin = sx, end = 0;
      for (long r : {z * sy + y, z * sy + y + 1, (z + 1) * sy + y, (z + 1) * sy + y + 1})
        if (row_end[r] > row_begin[r]) begin = std::min<long>(begin, row_begin[r] - 1), end = std::max<long>(end, row_end[r]);
      if (begin >= end) continue;
      row = {static_cast<int>(begin), static_cast<int>(end), size - begin};
      size += end - begin;
    }
    layer.cases.resize(static_cast<std::size_t>(size));
    layer.first.resize(static_cast<std::size_t>(size));
    std::vector<std::uint8_t> column(static_cast<std::size_t>(sx), 0);
    int vertices = 0;
    long triangles = 0;
    for (long y = 0; y < sy - 1; ++y) {
      const CubeRow& row = layer.rows[y];
      if (row.begin == row.end) continue;
      // The inside bits of each column of four corners, then each cube's case from its two columns. The
      // columns are compared in chunks, the last one moved back to end with the row: bits beyond the
      // range are as true as those in it; the padding columns at either end stay 0.
      const float *v0 = values(y, z), *v1 = values(y + 1, z), *v2 = values(y, z + 1), *v3 = values(y + 1, z + 1);
      auto bits = [&](long x) {
        return static_cast<std::uint8_t>((v0[x - 1] > iso) | (v1[x - 1] > iso) << 2 | (v2[x - 1] > iso) << 4 |
                                         (v3[x - 1] > iso) << 6);
      };
      const long lo = std::max<long>(row.begin, 1), hi = std::min<long>(row.end, d.x());
      if (d.x() < kChunk) {
        for (long x = lo; x <= hi; ++x) column[x] = bits(x);
      } else {
        for (long x = lo;; x += kChunk) {
          x = std::min<long>(x, d.x() + 1 - kChunk);
          std::uint8_t chunk[kChunk];
          for (int k = 0; k < kChunk; ++k) chunk[k] = bits(x + k);
          std::copy_n(chunk, kChunk, &column[x]);
          if (x + kChunk > hi) break;
        }
      }
      std::uint8_t* cases = layer.cases.data();
      int* first = layer.first.data();
      for (long x = row.begin; x < row.end; ++x) {
        const int c = column[x] | column[x + 1] << 1;
        cases[row.offset + x] = static_cast<std::uint8_t>(c);
        first[row.offset + x] = vertices;
        vertices += flat.owned[c];
        triangles += flat.triangles[c];
      }
    }
    layer_vertices[index + 1] = vertices;
    layer_triangles[index + 1] = triangles;
  });
  for (std::size_t z = 1; z < layer_vertices.size(); ++z) {
    layer_vertices[z] += layer_vertices[z - 1];
    layer_triangles[z] += layer_triangles[z - 1];
  }

  TriangleSoup soup;
  soup.vertices.resize(static_cast<std::size_t>(layer_vertices.back()));
  soup.triangles.resize(static_cast<std::size_t>(layer_triangles.back()));
  auto value = [&](long x, long y, long z) { return at(values(y, z), x); };
  // Where the iso value crosses the edge from padded voxel (x, y, z), of value va, along axis, kept 1%
  // inside it so that no triangle collapses.
  auto edge_position = [&](long x, long y, long z, float va, int axis) {
    const float vb = value(x + (axis == 0), y + (axis == 1), z + (axis == 2));
    Eigen::Vector3d v(static_cast<double>(x - 1), static_cast<double>(y - 1), static_cast<double>(z - 1));
    v[axis] += std::clamp(static_cast<double>(iso - va) / (vb - va), 0.01, 0.99);
    return Eigen::Vector3d(grid.origin + grid.voxel * v);
  };
  const double h = grid.voxel, ox = grid.origin.x(), oy = grid.origin.y(), oz = grid.origin.z();
  const float level = iso; // a copy the compiler need not reload after every store
  Eigen::Vector3d* const vertices = soup.vertices.data();
  std::array<int, 3>* const triangles = soup.triangles.data();
  const std::int8_t* const slots = flat.slot.data();
  parallel_for(static_cast<std::size_t>(sz - 1), [&](std::size_t index) {
    const long z = static_cast<long>(index);
    const Layer& layer = layers[index];
    const Layer& above = layers[index + 1];
    const int base = static_cast<int>(layer_vertices[index]), base_above = static_cast<int>(layer_vertices[index + 1]);
    std::array<int, 3>* out = triangles + layer_triangles[index];
    const double gz = static_cast<double>(z - 1), pz = oz + h * gz;
    // The lists of the cube rows that own the edges of a row's cubes, by a corner's y and z bits.
    const std::array<const std::uint8_t*, 4> cases = {layer.cases.data(), layer.cases.data(), above.cases.data(),
                                                      above.cases.data()};
    const std::array<const int*, 4> first = {layer.first.data(), layer.first.data(), above.first.data(),
                                             above.first.data()};
    const std::array<int, 4> owner_base = {base, base, base_above, base_above};
    for (long y = 0; y < sy - 1; ++y) {
      const CubeRow& row = layer.rows[y];
      if (row.begin == row.end) continue;
      const std::array<long, 4> offset = {row.offset, layer.rows[y + 1].offset, above.rows[y].offset,
                                          above.rows[y + 1].offset};
      const float *v0 = values(y, z), *vy = values(y + 1, z), *vz = values(y, z + 1);
      const double gy = static_cast<double>(y - 1), py = oy + h * gy;
      for (long x = row.begin; x < row.end; ++x) {
        const int c = cases[0][row.offset + x];
        if (c == 0 || c == 255) continue;
        const int own = base + first[0][row.offset + x];
        int next = own;
        const float va = at(v0, x);
        const double gx = static_cast<double>(x - 1), px = ox + h * gx;
        auto crossing = [&](float vb) { return std::clamp(static_cast<double>(level - va) / (vb - va), 0.01, 0.99); };
        const int b0 = c & 1;
        if (b0 != ((c >> 1) & 1)) vertices[next++] = {ox + h * (gx + crossing(at(v0, x + 1))), py, pz};
        if (b0 != ((c >> 2) & 1)) vertices[next++] = {px, oy + h * (gy + crossing(at(vy, x))), pz};
        if (b0 != ((c >> 4) & 1)) vertices[next++] = {px, py, oz + h * (gz + crossing(at(vz, x)))};
        if (flat.centres[c] != 0)
          for (const auto& loop : table[c].centred_loops) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (int e : loop) {
              const int a = kEdges[e].a;
              const long ax = x + (a & 1), ay = y + ((a >> 1) & 1), az = z + ((a >> 2) & 1);
              sum += edge_position(ax, ay, az, value(ax, ay, az), kEdges[e].axis);
            }
            vertices[next++] = sum / static_cast<double>(loop.size());
          }
        for (const std::int8_t *s = slots + 3 * flat.first[c], *end = slots + 3 * flat.first[c + 1]; s != end; ++out)
          for (int k = 0; k < 3; ++k, ++s) {
            if (*s >= 12) {
              (*out)[k] = next - flat.centres[c] + *s - 12;
              continue;
            }
            // The edge's owner is crossed, as the edge is, so it lies in its row's range.
            const EdgeOwner& o = kOwners[*s];
            const long i = offset[o.row] + x + o.dx;
            (*out)[k] = owner_base[o.row] + first[o.row][i] + flat.rank[cases[o.row][i]][o.axis];
          }
      }
    }
  });
  return soup;
}

MeshArrays soup_arrays(const TriangleSoup& soup) {
  MeshArrays out;
  out.V.resize(static_cast<Eigen::Index>(soup.vertices.size()), 3);
  for (std::size_t v = 0; v < soup.vertices.size(); ++v) out.V.row(static_cast<Eigen::Index>(v)) = soup.vertices[v].transpose();
  out.F.resize(static_cast<Eigen::Index>(soup.triangles.size()), 3);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) out.F(static_cast<Eigen::Index>(f), k) = soup.triangles[f][static_cast<std::size_t>(k)];
  return out;
}

} // namespace gv
