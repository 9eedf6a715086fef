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

// A layer's crossed cubes, in scan order (see marching_cubes).
struct Layer {
  std::vector<long> cube;               // padded voxel of each crossed cube
  std::vector<int> first;               // its first vertex's number within the layer
  std::vector<std::uint8_t> cases;      // its case
  std::vector<int> row_begin, row_end;  // per cube row y, its crossed cubes' range in the lists
};

// The inside bytes and the layers' lists, kept from one call to the next on the calling thread: a
// frame's mesh takes a few milliseconds, of which allocating and growing these afresh took about a
// twelfth, and a sequence of frames meshes grids of about the same size.
struct Scratch {
  std::unique_ptr<std::uint8_t[]> inside;
  std::size_t inside_size = 0;
  std::vector<Layer> layers;
};

Scratch& scratch_space() {
  thread_local Scratch scratch;
  return scratch;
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
  // Every byte is written once: the padding zero, the grid's voxels in chunks that the compiler turns
  // into vector compares.
  Scratch& scratch = scratch_space();
  const auto voxels = static_cast<std::size_t>(sxy * sz);
  if (scratch.inside_size < voxels) scratch.inside.reset(new std::uint8_t[voxels]), scratch.inside_size = voxels;
  std::uint8_t* const inside = scratch.inside.get();
  // Per padded row (y, z), the first and one past the last voxel inside: most of a person's box is
  // empty, and the cubes of a row need looking at only where one of their four rows has voxels inside
  // (the trimming of Schroeder, Maynard & Geveci's flying edges).
  std::vector<int> row_begin(static_cast<std::size_t>(sy * sz), 0), row_end(row_begin.size(), 0);
  std::fill_n(&inside[0], sxy, 0);
  std::fill_n(&inside[(sz - 1) * sxy], sxy, 0);
  parallel_for(static_cast<std::size_t>(d.z()), [&](std::size_t z) {
    std::uint8_t* layer = &inside[static_cast<long>(z + 1) * sxy];
    std::fill_n(layer, sx, 0);
    std::fill_n(layer + (sy - 1) * sx, sx, 0);
    for (int y = 0; y < d.y(); ++y) {
      const float* row = &grid.value[grid.index(0, y, static_cast<int>(z))];
      const long r = static_cast<long>(z + 1) * sy + y + 1;
      std::uint8_t* out = &inside[r * sx + 1];
      out[-1] = out[d.x()] = 0;
      constexpr int kChunk = 16;
      int x = 0;
      for (; x + kChunk <= d.x(); x += kChunk) {
        std::uint8_t chunk[kChunk];
        for (int k = 0; k < kChunk; ++k) chunk[k] = row[x + k] > iso;
        std::copy_n(chunk, kChunk, out + x);
      }
      for (; x < d.x(); ++x) out[x] = row[x] > iso;
      int begin = 0, end = d.x();
      while (begin < end && !out[begin]) ++begin;
      while (end > begin && !out[end - 1]) --end;
      if (begin < end) row_begin[r] = begin + 1, row_end[r] = end + 1;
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

  // Layer z's crossed cubes (neither all inside nor all outside) own their triangles and the vertices
  // they own by their case (the crossed edges that leave their lowest corner towards +x, +y, +z, then
  // their loop centres), numbered in scan order. Counting first, then filling at offsets from the layers'
  // prefix sums, makes the output the same whatever the thread count, without a map from edges to
  // vertices; the interior of the body, all inside, is passed over once. Each layer keeps only its
  // crossed cubes, in scan order, with the number of their first vertex within the layer: a cube finds
  // the vertices of its neighbours' edges by walking the lists of the four rows it touches alongside its
  // own, as flying edges walks its edge rows, and nothing of the size of the grid is allocated but the
  // inside bits.
  if (scratch.layers.size() < static_cast<std::size_t>(sz)) scratch.layers.resize(static_cast<std::size_t>(sz));
  std::vector<Layer>& layers = scratch.layers;
  layers[static_cast<std::size_t>(sz - 1)].cube.clear(); // the last padded layer holds no crossed cubes
  std::vector<long> layer_vertices(static_cast<std::size_t>(sz), 0), layer_triangles(layer_vertices.size(), 0);
  parallel_for(static_cast<std::size_t>(sz - 1), [&](std::size_t index) {
    const long z = static_cast<long>(index);
    Layer& layer = layers[index];
    layer.cube.clear();
    layer.first.clear();
    layer.cases.clear();
    layer.row_begin.assign(static_cast<std::size_t>(sy), 0);
    layer.row_end.assign(static_cast<std::size_t>(sy), 0);
    std::vector<std::uint8_t> column(static_cast<std::size_t>(sx + 1)), cases(static_cast<std::size_t>(sx));
    int vertices = 0;
    long triangles = 0;
    for (long y = 0; y < sy - 1; ++y) {
      long begin, end;
      cube_range(y, z, begin, end);
      layer.row_begin[y] = static_cast<int>(layer.cube.size());
      if (begin < end) {
        const long row = (z * sy + y) * sx;
        const std::uint8_t *r0 = &inside[row], *r1 = r0 + sx, *r2 = r0 + sxy, *r3 = r2 + sx;
        // The inside bits of each column of four corners, then each cube's case from its two columns.
        for (long x = begin; x <= end; ++x)
          column[x] = static_cast<std::uint8_t>(r0[x] | r1[x] << 2 | r2[x] << 4 | r3[x] << 6);
        for (long x = begin; x < end; ++x) cases[x] = static_cast<std::uint8_t>(column[x] | column[x + 1] << 1);
        for (long x = begin; x < end; ++x) {
          const int c = cases[x];
          if (c == 0 || c == 255) continue;
          layer.cube.push_back(row + x);
          layer.first.push_back(vertices);
          layer.cases.push_back(static_cast<std::uint8_t>(c));
          vertices += flat.owned[c];
          triangles += flat.triangles[c];
        }
      }
      layer.row_end[y] = static_cast<int>(layer.cube.size());
    }
    layer_vertices[index + 1] = vertices;
    layer_triangles[index + 1] = triangles;
  });
  for (std::size_t z = 1; z < layer_vertices.size(); ++z) {
    layer_vertices[z] += layer_vertices[z - 1];
    layer_triangles[z] += layer_triangles[z - 1];
  }
  // The number, within cube c's own vertices, of its vertex on the edge along axis (when crossed).
  std::array<std::array<std::uint8_t, 3>, 256> rank{};
  for (int c = 0; c < 256; ++c)
    for (int axis = 0, n = 0; axis < 3; ++axis) {
      rank[c][axis] = static_cast<std::uint8_t>(n);
      n += (c & 1) != ((c >> (1 << axis)) & 1);
    }

  TriangleSoup soup;
  soup.vertices.resize(static_cast<std::size_t>(layer_vertices.back()));
  soup.triangles.resize(static_cast<std::size_t>(layer_triangles.back()));
  auto value = [&](long x, long y, long z) {
    if (x < 1 || y < 1 || z < 1 || x > d.x() || y > d.y() || z > d.z()) return 0.0f;
    return grid.value[grid.index(static_cast<int>(x - 1), static_cast<int>(y - 1), static_cast<int>(z - 1))];
  };
  // Where the iso value crosses the edge from padded voxel (x, y, z), of value va, along axis, kept 1%
  // inside it so that no triangle collapses.
  auto edge_position = [&](long x, long y, long z, float va, int axis) {
    const float vb = value(x + (axis == 0), y + (axis == 1), z + (axis == 2));
    const double s = std::clamp(static_cast<double>(iso - va) / (vb - va), 0.01, 0.99);
    Eigen::Vector3d v(static_cast<double>(x - 1), static_cast<double>(y - 1), static_cast<double>(z - 1));
    v[axis] += s;
    return Eigen::Vector3d(grid.origin + grid.voxel * v);
  };
  parallel_for(static_cast<std::size_t>(sz - 1), [&](std::size_t index) {
    const long z = static_cast<long>(index);
    const Layer& layer = layers[index];
    long next_triangle = layer_triangles[index];
    for (long y = 0; y < sy - 1; ++y) {
      // Cursors into the crossed cubes of rows (y, z), (y + 1, z), (y, z + 1), (y + 1, z + 1), by a
      // corner's y and z bits; each moves forward only, as this row's cubes do, and the owner of an
      // edge at corner a is the cube at the cursor of a's row or the next one. The last padded row and
      // layer hold no crossed cubes.
      std::array<const Layer*, 4> near{};
      std::array<int, 4> cursor{};
      for (int k = 0; k < 4; ++k) {
        near[k] = &layers[index + (k >> 1)];
        const long r = y + (k & 1);
        cursor[k] = r < sy - 1 && index + (k >> 1) < static_cast<std::size_t>(sz - 1) ? near[k]->row_begin[r] : 0;
      }
      for (int i = layer.row_begin[y]; i < layer.row_end[y]; ++i) {
        const long p = layer.cube[i];
        const int c = layer.cases[i];
        const long x = p - (z * sy + y) * sx;
        int next = static_cast<int>(layer_vertices[index]) + layer.first[i];
        const int first = next;
        if (flat.owned[c] != 0) {
          const float va = value(x, y, z);
          for (int axis = 0; axis < 3; ++axis)
            if ((c & 1) != ((c >> (1 << axis)) & 1)) soup.vertices[next++] = edge_position(x, y, z, va, axis);
          for (const auto& loop : table[c].centred_loops) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (int e : loop) {
              const int a = kEdges[e].a;
              const long ax = x + (a & 1), ay = y + ((a >> 1) & 1), az = z + ((a >> 2) & 1);
              sum += edge_position(ax, ay, az, value(ax, ay, az), kEdges[e].axis);
            }
            soup.vertices[next++] = sum / static_cast<double>(loop.size());
          }
        }
        // Each cursor at the first crossed cube of its row at or after this cube's x.
        for (int k = 0; k < 4; ++k) {
          const long here = p + (k & 1) * sx + (k >> 1) * sxy;
          while (cursor[k] < static_cast<int>(near[k]->cube.size()) && near[k]->cube[cursor[k]] < here) ++cursor[k];
        }
        const int centres = first + flat.owned[c] - flat.centres[c];
        for (int t = flat.first[c]; t < flat.first[c + 1]; ++t) {
          auto& out = soup.triangles[static_cast<std::size_t>(next_triangle++)];
          for (int k = 0; k < 3; ++k) {
            const int s = flat.slot[3 * t + k];
            if (s >= 12) {
              out[k] = centres + s - 12;
              continue;
            }
            // The edge's owner: the cube at corner a, which is crossed, as the edge is.
            const int a = kEdges[s].a, row = a >> 1;
            const long q = p + corner[a];
            const Layer& owner = *near[row];
            const int j = cursor[row] + (owner.cube[cursor[row]] < q);
            out[k] = static_cast<int>(layer_vertices[index + (a >> 2)]) + owner.first[j] +
                     rank[owner.cases[j]][kEdges[s].axis];
          }
        }
      }
    }
  });
  return soup;
}

} // namespace gv
