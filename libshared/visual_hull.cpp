#include "libshared/visual_hull.h"

#include "libshared/error.h"
#include "libshared/memory_check.h"
#include "libshared/parallel_for.h"
#include "libshared/populated.h"

#include <algorithm>
#include <cmath>

namespace gv {
namespace {

// One camera's silhouette with a summed-area table, so that "how much of this rectangle is person" costs
// four look-ups whatever its size. The table covers only the bounding rectangle of the person's pixels
// (beyond it the sums stop changing), and the mask is the caller's: a fresh page costs more here than the
// arithmetic of its pixels. Then the camera's projection unrolled here (Camera::project's model,
// inlined): the carving loops project tens of millions of points. A pinhole view (no distortion, K's
// last row 0 0 1) projects with one 3×4 matrix P = K·[R | t], whose last row gives the depth.
struct View {
  Eigen::Matrix3d R, K;
  Eigen::Vector3d t;
  Eigen::Matrix<double, 5, 1> dist;
  bool distorted;
  bool pinhole;
  Eigen::Matrix<double, 3, 4> P;
  int width, height;
  cv::Mat mask;                 // 8-bit, >= 128 = person
  int left, top, right, bottom; // the person's pixels lie in [left, right) × [top, bottom)
  std::vector<int> sum;         // (right − left + 1) × (bottom − top + 1): person pixels above and left

  long count(int x0, int y0, int x1, int y1) const { // [x0, x1) × [y0, y1), inside the image
    const int stride = right - left + 1;
    x0 = std::clamp(x0, left, right) - left, x1 = std::clamp(x1, left, right) - left;
    const int* above = &sum[static_cast<std::size_t>(std::clamp(y0, top, bottom) - top) * stride];
    const int* below = &sum[static_cast<std::size_t>(std::clamp(y1, top, bottom) - top) * stride];
    return below[x1] - above[x1] - below[x0] + above[x0];
  }
  bool person(int x, int y) const { return mask.ptr<unsigned char>(y)[x] >= 128; }

  Eigen::Vector3d to_camera(const Eigen::Vector3d& X) const { return R * X + t; }
  Eigen::Vector3d homogeneous(const Eigen::Vector3d& X) const { return P.leftCols<3>() * X + P.col(3); }
  // The pixel of camera coordinates x (x.z() > 0).
  Eigen::Vector2d pixel(const Eigen::Vector3d& x) const {
    double u = x.x() / x.z(), v = x.y() / x.z();
    if (distorted) {
      const double r2 = u * u + v * v;
      const double radial = 1 + r2 * (dist[0] + r2 * (dist[1] + r2 * dist[4]));
      const double du = u * radial + 2 * dist[2] * u * v + dist[3] * (r2 + 2 * u * u);
      const double dv = v * radial + dist[2] * (r2 + 2 * v * v) + 2 * dist[3] * u * v;
      u = du, v = dv;
    }
    const Eigen::Vector3d p = K * Eigen::Vector3d(u, v, 1);
    return {p.x() / p.z(), p.y() / p.z()};
  }
};

// What a view says of a point, or of every point of a box. NoAccept: some points rejected, the others
// without a vote (a box partly outside the image over background).
enum class Vote { Reject, Accept, None, Mixed, NoAccept };

// The bounding rectangle of the projected corners (one pixel larger, for lens curvature) contains the
// projection of the box for the small cells it is used on. The corners' camera coordinates are the
// lowest corner's plus the box's edges turned into the camera's frame; a pinhole view's, in homogeneous
// pixel coordinates, the same through P.
Vote box_vote(const View& v, const Eigen::AlignedBox3d& box, bool outside_rejects) {
  const Eigen::Vector3d size = box.sizes();
  const Eigen::Matrix3d M = v.pinhole ? Eigen::Matrix3d(v.P.leftCols<3>()) : v.R;
  const Eigen::Vector3d low = v.pinhole ? v.homogeneous(box.min()) : v.to_camera(box.min());
  const Eigen::Vector3d ex = M.col(0) * size.x(), ey = M.col(1) * size.y(), ez = M.col(2) * size.z();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  int behind = 0;
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d corner = low;
    if (i & 1) corner += ex;
    if (i & 2) corner += ey;
    if (i & 4) corner += ez;
    if (corner.z() <= 1e-9) {
      ++behind;
      continue;
    }
    const Eigen::Vector2d p =
        v.pinhole ? Eigen::Vector2d(corner.x() / corner.z(), corner.y() / corner.z()) : v.pixel(corner);
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  const Vote outside = outside_rejects ? Vote::Reject : Vote::None;
  if (behind == 8) return outside;
  if (behind > 0) return Vote::Mixed;
  // Pixel (i, j) covers [i − 0.5, i + 0.5): the rectangle's pixels whose centres may be hit.
  int px0 = static_cast<int>(std::floor(x0 - 0.5)), px1 = static_cast<int>(std::ceil(x1 + 1.5));
  int py0 = static_cast<int>(std::floor(y0 - 0.5)), py1 = static_cast<int>(std::ceil(y1 + 1.5));
  const int w = v.width, h = v.height;
  if (px1 <= 0 || py1 <= 0 || px0 >= w || py0 >= h) return outside;
  bool partly_outside = px0 < 0 || py0 < 0 || px1 > w || py1 > h;
  int cx0 = std::max(px0, 0), cy0 = std::max(py0, 0), cx1 = std::min(px1, w), cy1 = std::min(py1, h);
  long n = v.count(cx0, cy0, cx1, cy1);
  long area = static_cast<long>(cx1 - cx0) * (cy1 - cy0);
  if (n == 0) return partly_outside && !outside_rejects ? Vote::NoAccept : Vote::Reject;
  if (n == area && !partly_outside) return Vote::Accept;
  return Vote::Mixed;
}

Vote point_vote(const View& v, const Eigen::Vector3d& X, bool outside_rejects) {
  const Vote outside = outside_rejects ? Vote::Reject : Vote::None;
  double px, py;
  if (v.pinhole) {
    const Eigen::Vector3d q = v.homogeneous(X);
    if (q.z() <= 1e-9) return outside;
    px = q.x() / q.z(), py = q.y() / q.z();
  } else {
    const Eigen::Vector3d x = v.to_camera(X);
    if (x.z() <= 1e-9) return outside;
    const Eigen::Vector2d p = v.pixel(x);
    px = p.x(), py = p.y();
  }
  // The pixel whose square holds (px, py): lround's rounding (halves away from zero), without its
  // library call.
  if (!(px > -0.5 && py > -0.5 && px < v.width - 0.5 && py < v.height - 0.5)) return outside;
  const int ix = static_cast<int>(px), iy = static_cast<int>(py);
  return v.person(ix + (px - ix >= 0.5), iy + (py - iy >= 0.5)) ? Vote::Accept : Vote::Reject;
}

// The order in which one worker asks the views: the view that rejected last goes first, so that the
// points and cells a view rejects are mostly settled by one projection. Any order gives the same
// answers; this one only saves the views that would not have changed them.
struct ViewOrder {
  std::vector<int> view;
  explicit ViewOrder(std::size_t n) : view(n) {
    for (std::size_t i = 0; i < n; ++i) view[i] = static_cast<int>(i);
  }
  void rejected_by(std::size_t position) {
    std::rotate(view.begin(), view.begin() + static_cast<long>(position), view.begin() + static_cast<long>(position) + 1);
  }
};

// What the views said of a cell: the votes of the views that decided all of it, and which views left it
// open (Mixed or NoAccept). A view that decides a cell decides every finer cell and point in it alike
// (they project inside the cell's rectangle), so these ask only the open views: near a silhouette's edge
// that is the one or two views whose edge it is, not all N.
struct Decided {
  int rejects = 0, accepts = 0;
  unsigned char* open = nullptr; // per view: 1 = its vote depends on the point
};

// One worker's view order and the open-view flags of each level of its walk, the root's all open.
struct Walk {
  ViewOrder order;
  std::vector<unsigned char> open;
  static constexpr int kLevels = 8; // the walks are at most 5 levels deep (16 down to 1)
  explicit Walk(std::size_t n) : order(n), open(kLevels * n, 1) {}
  Decided root() { return {0, 0, open.data()}; }
  // The flags for the level below `d`.
  unsigned char* below(const Decided& d) { return d.open + order.view.size(); }
};

struct Carver {
  std::vector<View> views;
  int max_rejects = 0; // N − K
  bool outside_rejects = true;

  bool keep_point(const Eigen::Vector3d& X, ViewOrder& order, const Decided& cell) const {
    int rejects = cell.rejects, accepts = cell.accepts;
    for (std::size_t i = 0; i < order.view.size(); ++i) {
      if (!cell.open[order.view[i]]) continue;
      Vote vote = point_vote(views[order.view[i]], X, outside_rejects);
      if (vote == Vote::Reject && ++rejects > max_rejects) {
        order.rejected_by(i);
        return false;
      }
      accepts += vote == Vote::Accept;
    }
    return accepts >= 2;
  }

  // 1: every point is kept, 0: none is, −1: it depends, and then `inner` holds what the views decided
  // of the box (its open flags filled in; `cell`, the enclosing cell, decides the views it closed).
  int classify(const Eigen::AlignedBox3d& box, ViewOrder& order, const Decided& cell, Decided& inner) const {
    int rejects = cell.rejects, maybe_rejects = 0, accepts = cell.accepts, maybe_accepts = 0;
    for (std::size_t i = 0; i < order.view.size(); ++i) {
      const int v = order.view[i];
      inner.open[v] = 0;
      if (!cell.open[v]) continue;
      switch (box_vote(views[v], box, outside_rejects)) {
      case Vote::Reject:
        if (++rejects > max_rejects) {
          order.rejected_by(i);
          return 0;
        }
        break;
      case Vote::Accept: ++accepts; break;
      case Vote::Mixed: ++maybe_rejects, ++maybe_accepts, inner.open[v] = 1; break;
      case Vote::NoAccept: ++maybe_rejects, inner.open[v] = 1; break;
      case Vote::None: break;
      }
    }
    if (accepts + maybe_accepts < 2) return 0; // no point of it can reach two accepting views
    if (rejects + maybe_rejects <= max_rejects && accepts >= 2) return 1;
    inner.rejects = rejects, inner.accepts = accepts;
    return -1;
  }
};

// The bounding rectangle of v's person pixels and the summed-area table over it.
void summed_area(View& v) {
  v.left = v.width, v.top = v.height, v.right = 0, v.bottom = 0;
  for (int y = 0; y < v.height; ++y) {
    const unsigned char* row = v.mask.ptr<unsigned char>(y);
    int first = 0, last = v.width;
    while (first < v.width && row[first] < 128) ++first;
    if (first == v.width) continue;
    while (row[last - 1] < 128) --last;
    v.left = std::min(v.left, first), v.right = std::max(v.right, last);
    v.top = std::min(v.top, y), v.bottom = y + 1;
  }
  if (v.right <= v.left) v.left = v.right = v.top = v.bottom = 0;
  const int stride = v.right - v.left + 1;
  v.sum.assign(static_cast<std::size_t>(stride) * (v.bottom - v.top + 1), 0);
  for (int y = v.top; y < v.bottom; ++y) {
    const unsigned char* row = v.mask.ptr<unsigned char>(y);
    const int* above = &v.sum[static_cast<std::size_t>(y - v.top) * stride];
    int* below = &v.sum[static_cast<std::size_t>(y - v.top + 1) * stride];
    int run = 0;
    for (int x = v.left; x < v.right; ++x) {
      run += row[x] >= 128;
      below[x - v.left + 1] = above[x - v.left + 1] + run;
    }
  }
}

Carver make_carver(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks, int min_views,
                   bool outside_rejects) {
  const int n = static_cast<int>(cameras.size());
  if (static_cast<int>(masks.size()) != n)
    throw Error("", std::to_string(masks.size()) + " masks for " + std::to_string(n) + " cameras");
  int k = min_views == 0 ? n : min_views;
  if (k < 2 || k > n)
    throw UsageError("--min-views must be between 2 and the number of cameras (" + std::to_string(n) + ")");
  Carver carver;
  carver.max_rejects = n - k;
  carver.outside_rejects = outside_rejects;
  for (int i = 0; i < n; ++i) {
    const Camera& c = cameras[i];
    if (masks[i].cols != c.width || masks[i].rows != c.height)
      throw Error("", "camera " + c.name + ": mask is " + std::to_string(masks[i].cols) + "x" +
                          std::to_string(masks[i].rows) + ", the camera " + std::to_string(c.width) +
                          "x" + std::to_string(c.height));
    if (masks[i].type() != CV_8UC1) throw Error("", "camera " + c.name + ": mask is not 8-bit grey");
    const bool distorted = c.has_distortion();
    const bool pinhole = !distorted && c.K.row(2) == Eigen::RowVector3d(0, 0, 1);
    carver.views.push_back(View{c.R, c.K, c.t, c.dist, distorted, pinhole, c.projection(), c.width, c.height,
                                masks[i], 0, 0, 0, 0, {}});
  }
  parallel_for(carver.views.size(), [&](std::size_t i) { summed_area(carver.views[i]); });
  return carver;
}

constexpr int kBlock = 16; // voxels per side of the coarsest cells; a power of two

// A voxel of a cell that the views left undecided: the fraction of its s³ sample points that are kept
// (the centre alone when s = 1), asking only the views that `cell` left open. Deciding it as a box first
// would cost as many projections as its samples.
void sample_voxel(const Carver& carver, const VoxelGrid& grid, const Eigen::Vector3i& voxel, int subsamples,
                  ViewOrder& order, const Decided& cell, std::vector<float>& value) {
  const double h = grid.voxel;
  const Eigen::Vector3d centre = grid.origin + h * voxel.cast<double>();
  int kept = 0;
  for (int k = 0; k < subsamples; ++k)
    for (int j = 0; j < subsamples; ++j)
      for (int i = 0; i < subsamples; ++i) {
        Eigen::Vector3d offset = (Eigen::Vector3d(i, j, k) + Eigen::Vector3d::Constant(0.5)) / subsamples -
                                 Eigen::Vector3d::Constant(0.5);
        kept += carver.keep_point(subsamples == 1 ? centre : centre + h * offset, order, cell);
      }
  value[grid.index(voxel.x(), voxel.y(), voxel.z())] = static_cast<float>(kept) / (subsamples * subsamples * subsamples);
}

// Carves the cell of `size` voxels at `first` (voxel index of its lowest corner), inside the cell that
// `enclosing` describes, into `value`.
void carve_cell(const Carver& carver, const VoxelGrid& grid, const Eigen::Vector3i& first, int size,
                int subsamples, Walk& walk, const Decided& enclosing, std::vector<float>& value) {
  const Eigen::Vector3i last = (first + Eigen::Vector3i::Constant(size)).cwiseMin(grid.dims);
  if ((last.array() <= first.array()).any()) return;
  const double h = grid.voxel;
  if (size == 1) {
    sample_voxel(carver, grid, first, subsamples, walk.order, enclosing, value);
    return;
  }
  Eigen::AlignedBox3d box(grid.origin + h * (first.cast<double>() - Eigen::Vector3d::Constant(0.5)),
                          grid.origin + h * (last.cast<double>() - Eigen::Vector3d::Constant(0.5)));
  Decided cell{0, 0, walk.below(enclosing)};
  const int c = carver.classify(box, walk.order, enclosing, cell);
  if (c == 0) return;
  if (c == 1) {
    for (int z = first.z(); z < last.z(); ++z)
      for (int y = first.y(); y < last.y(); ++y)
        std::fill_n(&value[grid.index(first.x(), y, z)], last.x() - first.x(), 1.0f);
    return;
  }
  const int half = size / 2;
  for (int i = 0; i < 8; ++i)
    carve_cell(carver, grid, first + half * Eigen::Vector3i(i & 1, (i >> 1) & 1, (i >> 2) & 1), half, subsamples,
               walk, cell, value);
}

VoxelGrid carve(const Carver& carver, const Eigen::AlignedBox3d& box, double voxel, int subsamples) {
  VoxelGrid grid;
  grid.voxel = voxel;
  Eigen::Vector3d extent = box.sizes();
  for (int a = 0; a < 3; ++a) grid.dims[a] = std::max(1, static_cast<int>(std::ceil(extent[a] / voxel)));
  // Centre the grid on the box, so that a box that is not a multiple of the voxel loses nothing.
  grid.origin = box.center() - 0.5 * voxel * (grid.dims.cast<double>() - Eigen::Vector3d::Ones());
  double cells = static_cast<double>(grid.dims.x()) * grid.dims.y() * grid.dims.z();
  // The dense occupancy (a float a voxel) and the volume written from it, which holds at most as much.
  check_memory(2.0 * sizeof(float) * cells,
               "the box's " + std::to_string(grid.dims.x()) + "×" + std::to_string(grid.dims.y()) + "×" +
                   std::to_string(grid.dims.z()) + " voxels",
               "choose a larger --voxel or a smaller --box");
  if (cells > 2e9) throw UsageError("the box holds " + std::to_string(static_cast<long>(cells)) +
                                    " voxels, more than 2e9: choose a larger --voxel or a smaller --box");
  assign_populated(grid.value, static_cast<std::size_t>(cells), 0.0f);
  Eigen::Vector3i blocks = (grid.dims.array() + kBlock - 1) / kBlock;
  const std::size_t n = static_cast<std::size_t>(blocks.x()) * blocks.y() * blocks.z();
  // Blocks write disjoint voxels, so the result does not depend on the thread count.
  parallel_for(n, [&](std::size_t b) {
    Eigen::Vector3i cell(static_cast<int>(b % blocks.x()), static_cast<int>((b / blocks.x()) % blocks.y()),
                         static_cast<int>(b / (static_cast<std::size_t>(blocks.x()) * blocks.y())));
    Walk walk(carver.views.size());
    carve_cell(carver, grid, kBlock * cell, kBlock, subsamples, walk, walk.root(), grid.value);
  });
  return grid;
}

// The bounds of the cells of a 64³ division of `region` that some point of may be kept, one cell larger.
// Cells are kept unless the views surely reject them: conservative, so thin limbs stay in. The division
// is walked coarse to fine: a cell that the views reject or keep whole decides all the finer cells in
// it alike (each finer cell projects inside its coarser one's rectangle), so only the cells on the
// cones' boundary are divided further, and the result is that of testing every one of the 64³ cells.
Eigen::AlignedBox3d kept_bounds(const Carver& carver, const Eigen::AlignedBox3d& region) {
  constexpr int n = 64, start = 4; // the walk begins at a 4³ division, one work item per cell
  const Eigen::Vector3d h = region.sizes() / n;
  auto cell_min = [&](const Eigen::Vector3i& i) {
    return Eigen::Vector3d(region.min() + h.cwiseProduct(i.cast<double>()));
  };
  std::vector<Eigen::AlignedBox3d> kept(start * start * start);
  parallel_for(kept.size(), [&](std::size_t item) {
    Walk scratch(carver.views.size());
    Eigen::AlignedBox3d& box = kept[item];
    // The cell of `size` finest cells at finest cell `first`, inside the cell that `enclosing` describes.
    auto walk = [&](auto&& self, const Eigen::Vector3i& first, int size, const Decided& enclosing) -> void {
      const Eigen::Vector3d low = cell_min(first);
      Decided cell{0, 0, scratch.below(enclosing)};
      const int c = carver.classify(Eigen::AlignedBox3d(low, low + h * size), scratch.order, enclosing, cell);
      if (c == 0) return;
      if (c == 1 || size == 1) {
        box.extend(low - h), box.extend(cell_min(first + Eigen::Vector3i::Constant(size - 1)) + 2 * h);
        return;
      }
      const int half = size / 2;
      for (int i = 0; i < 8; ++i) self(self, first + half * Eigen::Vector3i(i & 1, (i >> 1) & 1, (i >> 2) & 1), half, cell);
    };
    const int i = static_cast<int>(item);
    walk(walk, (n / start) * Eigen::Vector3i(i % start, (i / start) % start, i / (start * start)), n / start,
         scratch.root());
  });
  Eigen::AlignedBox3d box;
  for (const auto& b : kept) box.extend(b);
  return box;
}

Eigen::AlignedBox3d silhouette_box(const std::vector<Camera>& cameras, const Carver& carver) {
  Eigen::AlignedBox3d centres;
  for (const Camera& c : cameras) centres.extend(c.centre());
  double side = 2 * centres.sizes().maxCoeff();
  if (!(side > 0)) throw Error("", "the cameras are all at one point");
  Eigen::AlignedBox3d cube(centres.center() - Eigen::Vector3d::Constant(side / 2),
                           centres.center() + Eigen::Vector3d::Constant(side / 2));
  // Twice: the second pass divides the first one's box, so the result is tight to a few cells of it.
  Eigen::AlignedBox3d box = kept_bounds(carver, cube);
  return box.isEmpty() ? box : kept_bounds(carver, box);
}

} // namespace

Eigen::AlignedBox3d silhouette_box(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks,
                                   int min_views, bool outside_rejects) {
  return silhouette_box(cameras, make_carver(cameras, masks, min_views, outside_rejects));
}

VoxelGrid visual_hull(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks,
                      const HullOptions& options) {
  if (!(options.voxel > 0)) throw UsageError("--voxel must be positive");
  if (options.subsamples < 1 || options.subsamples > 8) throw UsageError("--subsamples must be 1..8");
  Carver carver = make_carver(cameras, masks, options.min_views, options.outside_rejects);
  Eigen::AlignedBox3d box = options.box.isEmpty() ? silhouette_box(cameras, carver) : options.box;
  if (box.isEmpty()) throw Error("", "the silhouette cones do not intersect: the hull is empty");
  VoxelGrid grid = carve(carver, box, options.voxel, options.subsamples);
  if (grid.occupied() == 0) throw Error("", "the hull is empty");
  return grid;
}

std::vector<unsigned char> in_visual_hull(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks,
                                          const std::vector<Eigen::Vector3d>& points, int min_views,
                                          bool outside_rejects) {
  const Carver carver = make_carver(cameras, masks, min_views, outside_rejects);
  std::vector<unsigned char> inside(points.size());
  constexpr std::size_t chunk = 4096;
  // Each chunk writes its own flags, so the result does not depend on the thread count.
  parallel_for((points.size() + chunk - 1) / chunk, [&](std::size_t c) {
    Walk walk(carver.views.size());
    for (std::size_t i = c * chunk; i < std::min(points.size(), (c + 1) * chunk); ++i)
      inside[i] = carver.keep_point(points[i], walk.order, walk.root());
  });
  return inside;
}

} // namespace gv
