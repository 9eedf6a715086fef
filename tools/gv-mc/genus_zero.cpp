#include "tools/gv-mc/genus_zero.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <vector>

namespace gv {
namespace {

// A 3×3×3 neighbourhood as 27 bits, bit (z·9 + y·3 + x) for offset (x − 1, y − 1, z − 1). Dilations
// shift the bits and drop those that wrapped into the next row or plane.
constexpr unsigned kAll = (1u << 27) - 1, kCentre = 1u << 13;

constexpr unsigned bits_where(bool (*keep)(int)) {
  unsigned m = 0;
  for (int i = 0; i < 27; ++i)
    if (keep(i)) m |= 1u << i;
  return m;
}
constexpr unsigned kX0 = bits_where([](int i) { return i % 3 == 0; });
constexpr unsigned kX2 = bits_where([](int i) { return i % 3 == 2; });
constexpr unsigned kY0 = bits_where([](int i) { return i / 3 % 3 == 0; });
constexpr unsigned kY2 = bits_where([](int i) { return i / 3 % 3 == 2; });
// The 6 face neighbours and the 18 face or edge neighbours of the centre, the centre left out.
constexpr unsigned kN6 = (1u << 4) | (1u << 10) | (1u << 12) | (1u << 14) | (1u << 16) | (1u << 22);
constexpr unsigned kN18 = bits_where([](int i) {
  int off = (i % 3 != 1) + (i / 3 % 3 != 1) + (i / 9 != 1);
  return off == 1 || off == 2;
});

unsigned grow_x(unsigned m) { return m | ((m << 1) & ~kX0) | ((m >> 1) & ~kX2); }
unsigned grow_y(unsigned m) { return m | ((m << 3) & ~kY0) | ((m >> 3) & ~kY2); }
unsigned grow_z(unsigned m) { return (m | (m << 9) | (m >> 9)) & kAll; }
unsigned grow_6(unsigned m) { return grow_x(m) | grow_y(m) | grow_z(m); }
unsigned grow_18(unsigned m) { return grow_x(grow_y(m)) | grow_x(grow_z(m)) | grow_y(grow_z(m)); }

// The number of components of `set` under the adjacency `grow`, counted up to 2.
template <class Grow> int components(unsigned set, Grow grow) {
  int count = 0;
  while (set && count < 2) {
    unsigned part = set & (~set + 1);
    for (unsigned next = grow(part) & set; next != part; next = grow(part) & set) part = next;
    set &= ~part;
    ++count;
  }
  return count;
}

} // namespace

// Bertrand & Malandain's topological numbers for the pair (6+, 18): T6+ counts the 6-components of the
// solid within the geodesic neighbourhood N6^3 (reached from the face neighbours in three 6-steps inside
// the 26-neighbourhood), T18 the 18-components of the background within N18^2. The centre is simple
// when both are 1.
bool is_simple_6_18(unsigned solid) {
  const unsigned x = solid & kAll & ~kCentre, background = ~solid & kAll & ~kCentre;
  unsigned g6 = kN6 & x;
  g6 = grow_6(g6) & x;
  g6 = grow_6(g6) & x;
  if (components(g6, grow_6) != 1) return false;
  unsigned g18 = grow_18(kN18 & background) & background;
  return components(g18, grow_18) == 1;
}

namespace {

// The working box: the largest component's bounds and one voxel more on every side, so that every voxel
// of the component and its cavities has its 26 neighbours in the box.
struct Box {
  Eigen::Vector3i low, size;
  long sx = 0, sxy = 0;
  long count() const { return sxy * size.z(); }
  long at(int x, int y, int z) const { return (z * static_cast<long>(size.y()) + y) * sx + x; }
};

// The 6-components of the voxels above iso; returns the label of every voxel (−1 for empty ones) and
// the label of the largest (the first in scan order among equals).
int label_components(const VoxelGrid& grid, float iso, std::vector<int>& label, std::vector<long>& sizes) {
  const Eigen::Vector3i& d = grid.dims;
  label.assign(grid.value.size(), -1);
  std::vector<Eigen::Vector3i> stack;
  for (int z = 0; z < d.z(); ++z)
    for (int y = 0; y < d.y(); ++y)
      for (int x = 0; x < d.x(); ++x) {
        if (grid.value[grid.index(x, y, z)] <= iso || label[grid.index(x, y, z)] >= 0) continue;
        const int id = static_cast<int>(sizes.size());
        sizes.push_back(0);
        label[grid.index(x, y, z)] = id;
        stack.push_back({x, y, z});
        while (!stack.empty()) {
          const Eigen::Vector3i v = stack.back();
          stack.pop_back();
          ++sizes[id];
          for (int axis = 0; axis < 3; ++axis)
            for (int step : {-1, 1}) {
              Eigen::Vector3i u = v;
              u[axis] += step;
              if (u[axis] < 0 || u[axis] >= d[axis]) continue;
              const std::size_t i = grid.index(u.x(), u.y(), u.z());
              if (grid.value[i] > iso && label[i] < 0) label[i] = id, stack.push_back(u);
            }
        }
      }
  return static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
}

// Chamfer distance (3, 4, 5: face, edge, corner steps) from each voxel of `inside` to the nearest voxel
// outside it, in two raster passes.
std::vector<int> depth_of(const Box& box, const std::vector<std::uint8_t>& inside,
                          const std::array<long, 27>& offset) {
  std::vector<int> depth(static_cast<std::size_t>(box.count()), 0);
  std::array<int, 27> weight{};
  for (int k = 0; k < 27; ++k) {
    int steps = (k % 3 != 1) + (k / 3 % 3 != 1) + (k / 9 != 1);
    weight[k] = steps == 1 ? 3 : steps == 2 ? 4 : 5;
  }
  for (long p = 0; p < box.count(); ++p)
    if (inside[p]) {
      int best = INT_MAX / 2;
      for (int k = 0; k < 13; ++k) best = std::min(best, depth[p + offset[k]] + weight[k]);
      depth[p] = best;
    }
  for (long p = box.count() - 1; p >= 0; --p)
    if (inside[p]) {
      int best = depth[p];
      for (int k = 14; k < 27; ++k) best = std::min(best, depth[p + offset[k]] + weight[k]);
      depth[p] = best;
    }
  return depth;
}

// The region to grow in (1) and the rest (0): the component and whatever of the rest no 18-path joins
// to the box's border, that is its cavities, with any smaller component inside them. A voxel that is
// not between voxels of the component along each of the three axes sees the border along a straight
// line, so only the voxels between them need flooding.
std::vector<std::uint8_t> region_to_grow(const Box& box, const std::vector<std::uint8_t>& component,
                                         const std::array<long, 27>& offset) {
  const int nx = box.size.x(), ny = box.size.y(), nz = box.size.z();
  // The component's extent along each axis through every line of the box, as [first, last].
  std::vector<std::array<int, 2>> along_x(static_cast<std::size_t>(ny) * nz, {INT_MAX, -1}),
      along_y(static_cast<std::size_t>(nx) * nz, {INT_MAX, -1}), along_z(static_cast<std::size_t>(nx) * ny, {INT_MAX, -1});
  auto widen = [](std::array<int, 2>& e, int v) { e = {std::min(e[0], v), std::max(e[1], v)}; };
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        if (component[box.at(x, y, z)]) {
          widen(along_x[static_cast<std::size_t>(z) * ny + y], x);
          widen(along_y[static_cast<std::size_t>(z) * nx + x], y);
          widen(along_z[static_cast<std::size_t>(y) * nx + x], z);
        }
  enum : std::uint8_t { kOut, kIn, kBetween };
  std::vector<std::uint8_t> region(static_cast<std::size_t>(box.count()), kOut);
  auto inside = [](const std::array<int, 2>& e, int v) { return e[0] < v && v < e[1]; };
  std::vector<long> between;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const long p = box.at(x, y, z);
        if (component[p]) {
          region[p] = kIn;
        } else if (inside(along_x[static_cast<std::size_t>(z) * ny + y], x) &&
                   inside(along_y[static_cast<std::size_t>(z) * nx + x], y) &&
                   inside(along_z[static_cast<std::size_t>(y) * nx + x], z)) {
          region[p] = kBetween;
          between.push_back(p);
        }
      }
  std::vector<long> stack;
  for (long p : between) {
    if (region[p] != kBetween) continue;
    bool sees_out = false;
    for (int k = 0; k < 27 && !sees_out; ++k) sees_out = ((kN18 >> k) & 1) && region[p + offset[k]] == kOut;
    if (!sees_out) continue;
    region[p] = kOut;
    stack.push_back(p);
    while (!stack.empty()) {
      const long q = stack.back();
      stack.pop_back();
      for (int k = 0; k < 27; ++k)
        if (((kN18 >> k) & 1) && region[q + offset[k]] == kBetween) region[q + offset[k]] = kOut, stack.push_back(q + offset[k]);
    }
  }
  for (auto& r : region) r = r != kOut;
  return region;
}

} // namespace

GenusZeroReport make_genus_zero(VoxelGrid& grid, float iso) {
  GenusZeroReport report;
  std::vector<int> label;
  std::vector<long> sizes;
  const int largest = label_components(grid, iso, label, sizes);
  if (sizes.empty()) return report;

  const Eigen::Vector3i& d = grid.dims;
  Eigen::Vector3i low = d, high = Eigen::Vector3i::Constant(-1);
  for (int z = 0; z < d.z(); ++z)
    for (int y = 0; y < d.y(); ++y)
      for (int x = 0; x < d.x(); ++x)
        if (label[grid.index(x, y, z)] == largest) {
          low = low.cwiseMin(Eigen::Vector3i(x, y, z));
          high = high.cwiseMax(Eigen::Vector3i(x, y, z));
        }
  Box box;
  box.low = low - Eigen::Vector3i::Ones();
  box.size = high - low + Eigen::Vector3i::Constant(3);
  box.sx = box.size.x();
  box.sxy = box.sx * box.size.y();
  std::array<long, 27> offset;
  for (int k = 0; k < 27; ++k) offset[k] = (k / 9 - 1) * box.sxy + (k / 3 % 3 - 1) * box.sx + (k % 3 - 1);
  // Box voxel (x, y, z) is grid voxel low + (x − 1, y − 1, z − 1); the box's border lies outside the
  // component's bounds (and perhaps outside the grid).
  std::vector<std::uint8_t> component(static_cast<std::size_t>(box.count()), 0);
  for (int z = 1; z + 1 < box.size.z(); ++z)
    for (int y = 1; y + 1 < box.size.y(); ++y)
      for (int x = 1; x + 1 < box.size.x(); ++x)
        component[box.at(x, y, z)] = label[grid.index(low.x() + x - 1, low.y() + y - 1, low.z() + z - 1)] == largest;
  const std::vector<std::uint8_t> target = region_to_grow(box, component, offset);
  const std::vector<int> depth = depth_of(box, target, offset);

  // Growth from the deepest voxel, deepest first, first come first served among equals. A voxel that is
  // not simple when its turn comes waits until a neighbour joins, which may make it simple.
  enum : std::uint8_t { kOutside, kWaiting, kQueued, kGrown };
  std::vector<std::uint8_t> state(static_cast<std::size_t>(box.count()));
  for (long p = 0; p < box.count(); ++p) state[p] = target[p] ? kWaiting : kOutside;
  const long seed = std::max_element(depth.begin(), depth.end()) - depth.begin();
  const int deepest = depth[seed];
  std::vector<std::vector<long>> bucket(static_cast<std::size_t>(deepest) + 1);
  std::vector<std::size_t> head(bucket.size(), 0);
  bucket[deepest].push_back(seed);
  state[seed] = kQueued;
  for (int level = deepest; level >= 0;) {
    if (head[level] == bucket[level].size()) {
      --level;
      continue;
    }
    const long p = bucket[level][head[level]++];
    state[p] = kWaiting;
    unsigned solid = 0;
    for (int k = 0; k < 27; ++k) solid |= static_cast<unsigned>(state[p + offset[k]] == kGrown) << k;
    if (p != seed && !is_simple_6_18(solid)) continue;
    state[p] = kGrown;
    for (int k = 0; k < 27; ++k) {
      const long q = p + offset[k];
      if (state[q] != kWaiting) continue;
      state[q] = kQueued;
      bucket[depth[q]].push_back(q);
      level = std::max(level, depth[q]);
    }
  }

  // A cut leaves the two ends of its bridge standing, and the ends of a ghost bridge (a thin web) are
  // ghost surface too. Where the cut is thin, they are taken back for a few voxels from the cut while a
  // voxel is no deeper than the cut was at its deepest, has no deeper neighbour (which would be the limb
  // or the body the bridge joins) and is simple, so the topology stays that of a ball. A thick handle,
  // which is more likely real, keeps its ends.
  constexpr int kRetraction = 3, kThinCut = 6; // voxels; chamfer depth (two face steps)
  struct Front {
    long voxel;
    int threshold, steps;
  };
  std::vector<Front> front;
  std::vector<std::uint8_t> cut(static_cast<std::size_t>(box.count()), 0);
  for (long p = 0; p < box.count(); ++p) cut[p] = component[p] && state[p] != kGrown;
  for (long p = 0; p < box.count(); ++p) {
    if (cut[p] != 1) continue;
    // One cut: a 26-connected piece of the voxels left out, with the depth of its deepest voxel.
    std::vector<long> piece{p};
    cut[p] = 2;
    int threshold = 0;
    for (std::size_t i = 0; i < piece.size(); ++i) {
      threshold = std::max(threshold, depth[piece[i]]);
      for (int k = 0; k < 27; ++k)
        if (cut[piece[i] + offset[k]] == 1) cut[piece[i] + offset[k]] = 2, piece.push_back(piece[i] + offset[k]);
    }
    if (threshold > kThinCut) continue;
    for (long q : piece)
      for (int k = 0; k < 27; ++k)
        if (state[q + offset[k]] == kGrown) front.push_back({q + offset[k], threshold, 1});
  }
  for (std::size_t i = 0; i < front.size(); ++i) {
    const Front f = front[i];
    if (state[f.voxel] != kGrown || depth[f.voxel] > f.threshold) continue;
    unsigned solid = 0;
    bool deeper = false;
    for (int k = 0; k < 27; ++k) {
      const long q = f.voxel + offset[k];
      solid |= static_cast<unsigned>(state[q] == kGrown) << k;
      deeper |= state[q] == kGrown && depth[q] > f.threshold;
    }
    if (deeper || !is_simple_6_18(solid)) continue;
    state[f.voxel] = kWaiting;
    if (f.steps == kRetraction) continue;
    for (int k = 0; k < 27; ++k)
      if (state[f.voxel + offset[k]] == kGrown) front.push_back({f.voxel + offset[k], f.threshold, f.steps + 1});
  }

  for (int z = 1; z + 1 < box.size.z(); ++z)
    for (int y = 1; y + 1 < box.size.y(); ++y)
      for (int x = 1; x + 1 < box.size.x(); ++x) {
        const long p = box.at(x, y, z);
        if (!target[p]) continue;
        float& v = grid.value[grid.index(low.x() + x - 1, low.y() + y - 1, low.z() + z - 1)];
        if (state[p] == kGrown && v <= iso) v = 1.0f, ++report.added;
        if (state[p] != kGrown && v > iso) v = 0.0f, ++report.removed;
      }
  return report;
}

} // namespace gv
