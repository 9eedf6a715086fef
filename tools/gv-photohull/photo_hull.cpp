#include "tools/gv-photohull/photo_hull.h"

#include "libshared/error.h"
#include "libshared/parallel_for.h"
#include "libshared/populated.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>

namespace gv {
namespace {

bool occupied(float v) { return v >= 0.5f; }

// Occupied voxels with a 6-neighbour that is empty or outside the grid, in index order.
std::vector<std::size_t> surface_voxels(const VoxelGrid& grid) {
  const Eigen::Vector3i d = grid.dims;
  std::vector<std::vector<std::size_t>> slices(static_cast<std::size_t>(d.z()));
  parallel_for(slices.size(), [&](std::size_t zi) {
    const int z = static_cast<int>(zi);
    for (int y = 0; y < d.y(); ++y)
      for (int x = 0; x < d.x(); ++x) {
        const std::size_t i = grid.index(x, y, z);
        if (!occupied(grid.value[i])) continue;
        const bool border = x == 0 || y == 0 || z == 0 || x + 1 == d.x() || y + 1 == d.y() || z + 1 == d.z();
        if (border || !occupied(grid.value[grid.index(x - 1, y, z)]) || !occupied(grid.value[grid.index(x + 1, y, z)]) ||
            !occupied(grid.value[grid.index(x, y - 1, z)]) || !occupied(grid.value[grid.index(x, y + 1, z)]) ||
            !occupied(grid.value[grid.index(x, y, z - 1)]) || !occupied(grid.value[grid.index(x, y, z + 1)]))
          slices[zi].push_back(i);
      }
  });
  std::vector<std::size_t> out;
  for (const auto& s : slices) out.insert(out.end(), s.begin(), s.end());
  return out;
}

Eigen::Vector3d voxel_centre(const VoxelGrid& grid, std::size_t i) {
  const auto nx = static_cast<std::size_t>(grid.dims.x()), ny = static_cast<std::size_t>(grid.dims.y());
  return grid.centre(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny)));
}

// Outward normal of a surface voxel: minus the occupancy gradient over its 3×3×3 neighbourhood
// (voxels outside the grid count as empty). Zero where the neighbourhood is symmetric.
Eigen::Vector3d voxel_normal(const VoxelGrid& grid, std::size_t i) {
  const auto nx = static_cast<std::size_t>(grid.dims.x()), ny = static_cast<std::size_t>(grid.dims.y());
  const Eigen::Vector3i v(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny)));
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector3i u = v + Eigen::Vector3i(dx, dy, dz);
        if ((u.array() < 0).any() || (u.array() >= grid.dims.array()).any()) continue;
        if (occupied(grid.value[grid.index(u.x(), u.y(), u.z())])) g += Eigen::Vector3d(dx, dy, dz);
      }
  const double length = g.norm();
  return length > 0 ? Eigen::Vector3d(-g / length) : Eigen::Vector3d::Zero();
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// The convex hull of the projected cube corners, counter-clockwise in image coordinates (Andrew's
// monotone chain); at most 6 of the 8 points.
int convex_hull(std::array<Eigen::Vector2d, 8> p, std::array<Eigen::Vector2d, 16>& hull) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  int k = 0;
  for (int i = 0; i < 8; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (int i = 6, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  return k - 1;
}

// Per camera, per surface voxel: the pixels inside the silhouette that name it. Integer sums, so the
// totals are exact whatever order they are added in.
struct Gathered {
  std::int32_t n = 0;
  std::array<std::int32_t, 3> sum{};     // R, G, B
  std::array<std::int64_t, 3> squares{}; // of R, G, B
};

// One camera's item buffer over the rectangle of its image that the hull can cover (found once: the
// carving only shrinks the hull), kept between passes: carving a voxel changes only the pixels that named
// it, where the ray goes on to whatever lies behind (a voxel it uncovers was interior, so behind an
// occupied neighbour everywhere else), so each pass redraws only those pixels.
struct View {
  const Camera* camera;
  const cv::Mat* image;
  const cv::Mat* mask;
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1; // the rectangle, inclusive; empty when x1 < x0
  std::vector<std::int32_t> item;       // grid index of the nearest surface voxel per pixel, −1 for none
  std::vector<float> depth;             // camera-space z of that voxel's centre
  std::vector<unsigned char> dirty;     // per pixel: to be redrawn
  std::vector<std::size_t> redrawn;     // the dirty pixels, in order
  std::vector<unsigned char> dirty_tile; // per kTile×kTile block of pixels: holds a dirty pixel
  std::vector<std::vector<std::int32_t>> bucket; // per block: the voxels whose footprints meet it
  int tiles_x = 0;
  std::vector<unsigned char> core;      // per pixel of the rectangle: inside the silhouette, not on its rim
};

// The item buffers are redrawn by blocks of kTile×kTile pixels: only the voxels whose footprints meet a
// block that holds a dirty pixel are drawn again.
constexpr int kTile = 8;

// The pixels that the occupied voxels' cubes can cover: the projection of their bounding box's corners
// (the whole image when one is behind the camera, where that projection says nothing).
void place(View& view, const VoxelGrid& hull, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) {
  const Camera& camera = *view.camera;
  double lo_x = 0, lo_y = 0, hi_x = camera.width - 1, hi_y = camera.height - 1;
  bool in_front = true;
  std::vector<Eigen::Vector2d> corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner = hull.centre(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()) +
                                   hull.voxel * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    in_front = in_front && camera.in_front(corner);
    if (in_front) corners.push_back(camera.project(corner));
  }
  if (in_front) {
    lo_x = hi_x = corners[0].x(), lo_y = hi_y = corners[0].y();
    for (const auto& c : corners) {
      lo_x = std::min(lo_x, c.x()), hi_x = std::max(hi_x, c.x());
      lo_y = std::min(lo_y, c.y()), hi_y = std::max(hi_y, c.y());
    }
  }
  view.x0 = std::max(0, static_cast<int>(std::floor(lo_x)));
  view.y0 = std::max(0, static_cast<int>(std::floor(lo_y)));
  view.x1 = std::min(camera.width - 1, static_cast<int>(std::ceil(hi_x)));
  view.y1 = std::min(camera.height - 1, static_cast<int>(std::ceil(hi_y)));
  const std::size_t pixels = view.x1 < view.x0 || view.y1 < view.y0 ? 0 :
      static_cast<std::size_t>(view.x1 - view.x0 + 1) * static_cast<std::size_t>(view.y1 - view.y0 + 1);
  assign_populated(view.item, pixels, std::int32_t{-1});
  assign_populated(view.depth, pixels, std::numeric_limits<float>::infinity());
  assign_populated(view.dirty, pixels, static_cast<unsigned char>(1));
  assign_populated(view.redrawn, pixels, std::size_t{0});
  for (std::size_t i = 0; i < pixels; ++i) view.redrawn[i] = i;
  assign_populated(view.core, pixels, static_cast<unsigned char>(0));
  const cv::Mat& mask = *view.mask;
  auto person = [&](int x, int y) { return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<unsigned char>(y, x) >= 128; };
  for (int y = view.y0; y <= view.y1; ++y)
    for (int x = view.x0; x <= view.x1; ++x)
      view.core[static_cast<std::size_t>(y - view.y0) * (view.x1 - view.x0 + 1) + (x - view.x0)] =
          person(x, y) && person(x - 1, y) && person(x + 1, y) && person(x, y - 1) && person(x, y + 1);
  view.tiles_x = (view.x1 - view.x0 + kTile) / kTile;
  view.dirty_tile.assign(pixels == 0 ? 0 : static_cast<std::size_t>(view.tiles_x) * ((view.y1 - view.y0 + kTile) / kTile), 1);
  view.bucket.assign(view.dirty_tile.size(), {});
}

// The eight corners of the cube of half-edge `half` around X, in pixels; false when one is not in front
// of the camera. Without lens distortion the projection is linear in homogeneous coordinates, so the
// corners are the centre's image plus or minus the images of the three half edges.
bool project_cube(const Camera& camera, const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector3d& X, double half,
                  std::array<Eigen::Vector2d, 8>& corners) {
  if (camera.has_distortion()) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner = X + half * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
      if (camera.to_camera(corner).z() <= 1e-9) return false;
      corners[k] = camera.project(corner);
    }
    return true;
  }
  const Eigen::Vector3d centre = P.leftCols<3>() * X + P.col(3);
  const Eigen::Matrix3d edges = half * P.leftCols<3>();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d h = centre + (k & 1 ? 1 : -1) * edges.col(0) + (k & 2 ? 1 : -1) * edges.col(1) +
                              (k & 4 ? 1 : -1) * edges.col(2);
    if (h.z() <= 1e-9) return false;
    corners[k] = h.hnormalized();
  }
  return true;
}

// Whether the pixel rectangle [x0, x1] × [y0, y1] of the image (inside the view's rectangle) meets a
// dirty tile.
bool meets_dirty(const View& view, int x0, int y0, int x1, int y1) {
  for (int ty = (y0 - view.y0) / kTile; ty <= (y1 - view.y0) / kTile; ++ty)
    for (int tx = (x0 - view.x0) / kTile; tx <= (x1 - view.x0) / kTile; ++tx)
      if (view.dirty_tile[static_cast<std::size_t>(ty) * view.tiles_x + tx]) return true;
  return false;
}

// The pixel rectangle, clamped to the view's, that a voxel's cube can cover: false when it is empty or
// a corner is behind the camera.
bool footprint(const View& view, const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector3d& X, double half,
               std::array<Eigen::Vector2d, 8>& corners, Eigen::Vector4i& box) {
  if (!project_cube(*view.camera, P, X, half, corners)) return false;
  double lo_x = corners[0].x(), hi_x = lo_x, lo_y = corners[0].y(), hi_y = lo_y;
  for (int k = 1; k < 8; ++k) {
    lo_x = std::min(lo_x, corners[k].x()), hi_x = std::max(hi_x, corners[k].x());
    lo_y = std::min(lo_y, corners[k].y()), hi_y = std::max(hi_y, corners[k].y());
  }
  box << std::max(view.x0, static_cast<int>(std::ceil(lo_x))), std::max(view.y0, static_cast<int>(std::ceil(lo_y))),
      std::min(view.x1, static_cast<int>(std::floor(hi_x))), std::min(view.y1, static_cast<int>(std::floor(hi_y)));
  return box[0] <= box[2] && box[1] <= box[3];
}

// Marks the pixels that name a voxel of `carved` (carved since the last drawing) for redrawing. They lie
// in the voxels' footprints, where the drawing put them: a look at those few pixels instead of every
// pixel of the view. Returns whether there is any.
bool mark_carved(View& view, const VoxelGrid& grid, const std::vector<std::size_t>& carved) {
  const int w = view.x1 - view.x0 + 1;
  for (const std::size_t i : view.redrawn) view.dirty[i] = 0;
  view.redrawn.clear();
  std::fill(view.dirty_tile.begin(), view.dirty_tile.end(), 0);
  const Eigen::Matrix<double, 3, 4> P = view.camera->projection();
  std::array<Eigen::Vector2d, 8> corners;
  Eigen::Vector4i box;
  for (const std::size_t v : carved) {
    if (!footprint(view, P, voxel_centre(grid, v), grid.voxel / 2, corners, box)) continue;
    for (int y = box[1]; y <= box[3]; ++y)
      for (int x = box[0]; x <= box[2]; ++x) {
        const std::size_t i = static_cast<std::size_t>(y - view.y0) * w + (x - view.x0);
        if (view.item[i] != static_cast<std::int32_t>(v)) continue;
        view.item[i] = -1, view.depth[i] = std::numeric_limits<float>::infinity(), view.dirty[i] = 1;
        view.redrawn.push_back(i);
        view.dirty_tile[static_cast<std::size_t>((y - view.y0) / kTile) * view.tiles_x + (x - view.x0) / kTile] = 1;
      }
  }
  return !view.redrawn.empty();
}

// Files the voxels that just joined the surface under the tiles their footprints meet, so that a redraw
// of a few dirty tiles looks at the voxels that can cover them and at no others.
void file(View& view, const VoxelGrid& grid, const std::vector<std::size_t>& fresh) {
  const Eigen::Matrix<double, 3, 4> P = view.camera->projection();
  std::array<Eigen::Vector2d, 8> corners;
  Eigen::Vector4i box;
  for (const std::size_t v : fresh) {
    if (!footprint(view, P, voxel_centre(grid, v), grid.voxel / 2, corners, box)) continue;
    for (int ty = (box[1] - view.y0) / kTile; ty <= (box[3] - view.y0) / kTile; ++ty)
      for (int tx = (box[0] - view.x0) / kTile; tx <= (box[2] - view.x0) / kTile; ++tx)
        view.bucket[static_cast<std::size_t>(ty) * view.tiles_x + tx].push_back(static_cast<std::int32_t>(v));
  }
}

// The surface voxels filed under a dirty tile, in index order.
std::vector<std::size_t> near_dirty(const View& view, const VoxelGrid& grid) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < view.dirty_tile.size(); ++t)
    if (view.dirty_tile[t])
      for (const std::int32_t v : view.bucket[t])
        if (occupied(grid.value[static_cast<std::size_t>(v)])) out.push_back(static_cast<std::size_t>(v));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Draws the voxels (surface voxels in index order) into the camera's dirty pixels: each pixel whose
// centre lies in the convex projection of a voxel's cube names the nearest such voxel (by the depth of
// its centre; the first in index order among equals, as a full redraw would).
void redraw(View& view, const VoxelGrid& grid, const std::vector<std::size_t>& voxels) {
  const Camera& camera = *view.camera;
  const int w = view.x1 - view.x0 + 1;
  const Eigen::Matrix<double, 3, 4> P = camera.projection();
  std::array<Eigen::Vector2d, 8> corners;
  std::array<Eigen::Vector2d, 16> hull;
  Eigen::Vector4i box;
  for (const std::size_t v : voxels) {
    const Eigen::Vector3d X = voxel_centre(grid, v);
    if (!footprint(view, P, X, grid.voxel / 2, corners, box) || !meets_dirty(view, box[0], box[1], box[2], box[3])) continue;
    const int m = convex_hull(corners, hull);
    if (m < 3) continue;
    const float z = static_cast<float>(camera.to_camera(X).z());
    for (int y = box[1]; y <= box[3]; ++y)
      for (int x = box[0]; x <= box[2]; ++x) {
        const std::size_t i = static_cast<std::size_t>(y - view.y0) * w + (x - view.x0);
        if (!view.dirty[i] || !(z < view.depth[i])) continue;
        const Eigen::Vector2d p(x, y);
        bool inside = true;
        for (int k = 0; k < m && inside; ++k) inside = cross(hull[k], hull[(k + 1) % m], p) >= 0;
        if (inside) view.depth[i] = z, view.item[i] = static_cast<std::int32_t>(v);
      }
  }
}

// Adds the colours of the redrawn pixels to the sums of the voxels that they now name (gathered is
// indexed by the voxels' ids). The other pixels still name the voxels whose sums hold them already; the
// sums of a carved voxel are never read again.
void gather(const View& view, const std::vector<std::int32_t>& id, std::vector<Gathered>& gathered) {
  const int w = view.x1 - view.x0 + 1;
  for (const std::size_t i : view.redrawn) {
    const std::int32_t v = view.item[i];
    if (v < 0 || !view.core[i]) continue;
    const int x = view.x0 + static_cast<int>(i % static_cast<std::size_t>(w)), y = view.y0 + static_cast<int>(i / static_cast<std::size_t>(w));
    const cv::Vec3b& bgr = view.image->at<cv::Vec3b>(y, x);
    Gathered& g = gathered[static_cast<std::size_t>(id[static_cast<std::size_t>(v)])];
    ++g.n;
    for (int c = 0; c < 3; ++c) {
      g.sum[c] += bgr[2 - c];
      g.squares[c] += bgr[2 - c] * bgr[2 - c];
    }
  }
}

struct Consistency {
  int views = 0;
  double sigma = 0;  // RMS over channels of the standard deviation of the views' means, 8-bit levels
  double within = 0; // RMS over channels of the pixels' standard deviation about their own view's mean
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
};

// A view within acos(kGrazing) of a voxel's tangent plane sees, through the voxel's footprint, surface
// points far from it: its colours are evidence of nothing. The voxel still occludes in that view.
constexpr double kGrazing = 0.25;

// The views of the voxel with the given id, centre X and normal, that face it. Each view's footprint is
// first averaged, so that texture finer than a voxel (a weave, a stripe edge crossing it) is not
// mistaken for disagreement; what is left is whether the views see the same colour.
Consistency consistency(const std::vector<std::vector<Gathered>>& per_camera, const std::vector<Eigen::Vector3d>& eyes,
                        std::size_t voxel_id, const Eigen::Vector3d& X, const Eigen::Vector3d& normal) {
  Consistency out;
  std::int64_t n = 0;
  std::array<std::int64_t, 3> sum{};
  double residual = 0; // sum over views, pixels and channels of the squared difference from the view's mean
  Eigen::Vector3d mean_of_means = Eigen::Vector3d::Zero(), squares_of_means = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < per_camera.size(); ++k) {
    const Gathered& g = per_camera[k][voxel_id];
    if (g.n == 0 || !(normal.isZero() || normal.dot((eyes[k] - X).normalized()) >= kGrazing)) continue;
    ++out.views;
    n += g.n;
    for (int c = 0; c < 3; ++c) {
      sum[c] += g.sum[c];
      const double m = static_cast<double>(g.sum[c]) / g.n;
      mean_of_means[c] += m;
      squares_of_means[c] += m * m;
      residual += std::max(0.0, static_cast<double>(g.squares[c]) - m * static_cast<double>(g.sum[c]));
    }
  }
  if (n == 0) return out;
  for (int c = 0; c < 3; ++c) out.mean[c] = static_cast<float>(static_cast<double>(sum[c]) / static_cast<double>(n) / 255);
  mean_of_means /= out.views;
  const Eigen::Vector3d variance = (squares_of_means / out.views - mean_of_means.cwiseAbs2()).cwiseMax(0.0);
  out.sigma = std::sqrt(variance.sum() / 3);
  if (n > out.views) out.within = std::sqrt(residual / (3.0 * static_cast<double>(n - out.views)));
  return out;
}

// The median σ over the surface voxels that enough views judge (0 when there are none).
double median_sigma(const std::vector<std::size_t>& surface, const std::vector<std::int32_t>& id,
                    const std::vector<Consistency>& judged, const PhotoHullOptions& options) {
  std::vector<double> sigma;
  for (const std::size_t v : surface) {
    const Consistency& j = judged[static_cast<std::size_t>(id[v])];
    if (j.views >= options.min_views) sigma.push_back(j.sigma);
  }
  if (sigma.empty()) return 0;
  std::nth_element(sigma.begin(), sigma.begin() + static_cast<long>(sigma.size() / 2), sigma.end());
  return sigma[sigma.size() / 2];
}

void check_inputs(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images,
                  const std::vector<cv::Mat>& masks, const PhotoHullOptions& options) {
  if (!(options.threshold >= 0)) throw UsageError("--threshold must be at least 0");
  if (!(options.adaptive >= 0)) throw UsageError("--adaptive must be at least 0");
  if (!(options.relative >= 0)) throw UsageError("--relative must be at least 0");
  if (options.min_views < 1) throw UsageError("--min-views must be at least 1");
  if (options.max_iterations < 1) throw UsageError("--iterations must be at least 1");
  if (images.size() != cameras.size() || masks.size() != cameras.size())
    throw Error("", std::to_string(images.size()) + " images and " + std::to_string(masks.size()) + " masks for " +
                        std::to_string(cameras.size()) + " cameras");
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const Camera& camera = cameras[c];
    const std::string size = std::to_string(camera.width) + "x" + std::to_string(camera.height);
    if (images[c].type() != CV_8UC3 || images[c].cols != camera.width || images[c].rows != camera.height)
      throw Error("", "camera " + camera.name + ": the image is not 8-bit BGR of the camera's size " + size);
    if (masks[c].type() != CV_8UC1 || masks[c].cols != camera.width || masks[c].rows != camera.height)
      throw Error("", "camera " + camera.name + ": the mask is not 8-bit of the camera's size " + size);
  }
}

// A hull made from these masks projects inside them (all of it, or all but what --min-views let
// through); one from another capture or frame mostly does not.
void check_hull_fits(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks, const VoxelGrid& hull) {
  std::vector<std::size_t> inside_voxels;
  for (std::size_t i = 0; i < hull.value.size(); ++i)
    if (occupied(hull.value[i])) inside_voxels.push_back(i);
  if (inside_voxels.empty()) throw Error("", "the hull is empty");
  std::vector<int> accepted(inside_voxels.size(), 0);
  parallel_for(inside_voxels.size(), [&](std::size_t k) {
    const Eigen::Vector3d X = voxel_centre(hull, inside_voxels[k]);
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!cameras[c].in_front(X)) continue;
      const Eigen::Vector2d p = cameras[c].project(X);
      const long x = std::lround(p.x()), y = std::lround(p.y());
      if (x >= 0 && y >= 0 && x < masks[c].cols && y < masks[c].rows &&
          masks[c].at<unsigned char>(static_cast<int>(y), static_cast<int>(x)) >= 128)
        ++accepted[k];
    }
  });
  long sum = 0;
  for (int a : accepted) sum += a;
  const double fraction = static_cast<double>(sum) / (static_cast<double>(inside_voxels.size()) * cameras.size());
  if (fraction < 0.5)
    throw Error("", "the hull does not fit this frame's silhouettes: its voxels project inside the masks " +
                        std::to_string(static_cast<int>(std::lround(100 * fraction))) + "% of the time");
}

// After the voxels `carved` (in index order) went: their occupied 6-neighbours that were interior join
// the surface (`fresh`), and every surface voxel within their 3×3×3 neighbourhoods needs its normal again
// (`renormal`, the fresh ones included). surface stays in index order. id ≥ 0 marks a voxel that has
// been on the surface.
void update_surface(const VoxelGrid& grid, const std::vector<std::size_t>& carved, const std::vector<std::int32_t>& id,
                    std::vector<std::size_t>& surface, std::vector<std::size_t>& fresh, std::vector<std::size_t>& renormal) {
  const Eigen::Vector3i d = grid.dims;
  const auto nx = static_cast<std::size_t>(d.x()), ny = static_cast<std::size_t>(d.y());
  fresh.clear(), renormal.clear();
  for (const std::size_t v : carved) {
    const Eigen::Vector3i p(static_cast<int>(v % nx), static_cast<int>((v / nx) % ny), static_cast<int>(v / (nx * ny)));
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i u = p + Eigen::Vector3i(dx, dy, dz);
          if ((u.array() < 0).any() || (u.array() >= d.array()).any()) continue;
          const std::size_t i = grid.index(u.x(), u.y(), u.z());
          if (!occupied(grid.value[i])) continue;
          if (id[i] < 0 && std::abs(dx) + std::abs(dy) + std::abs(dz) == 1) fresh.push_back(i);
          renormal.push_back(i);
        }
  }
  auto unique_sorted = [](std::vector<std::size_t>& list) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  };
  unique_sorted(fresh);
  // The neighbours that are neither on the surface nor fresh are interior: their normals are not needed.
  std::vector<std::size_t> kept;
  std::set_difference(surface.begin(), surface.end(), carved.begin(), carved.end(), std::back_inserter(kept));
  surface.clear();
  std::merge(kept.begin(), kept.end(), fresh.begin(), fresh.end(), std::back_inserter(surface));
  unique_sorted(renormal);
  std::vector<std::size_t> on_surface;
  std::set_intersection(renormal.begin(), renormal.end(), surface.begin(), surface.end(), std::back_inserter(on_surface));
  renormal.swap(on_surface);
}

} // namespace

PhotoHull photo_hull(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images,
                     const std::vector<cv::Mat>& masks, const VoxelGrid& hull, const PhotoHullOptions& options) {
  check_inputs(cameras, images, masks, options);
  check_hull_fits(cameras, masks, hull);
  Eigen::Vector3i lo = hull.dims, hi = Eigen::Vector3i::Constant(-1);
  for (int z = 0; z < hull.dims.z(); ++z)
    for (int y = 0; y < hull.dims.y(); ++y)
      for (int x = 0; x < hull.dims.x(); ++x)
        if (occupied(hull.value[hull.index(x, y, z)])) {
          lo = lo.cwiseMin(Eigen::Vector3i(x, y, z));
          hi = hi.cwiseMax(Eigen::Vector3i(x, y, z));
        }
  std::vector<View> views(cameras.size());
  parallel_for(views.size(), [&](std::size_t c) {
    views[c].camera = &cameras[c], views[c].image = &images[c], views[c].mask = &masks[c];
    place(views[c], hull, lo, hi);
  });

  PhotoHull out;
  out.grid.origin = hull.origin, out.grid.voxel = hull.voxel, out.grid.dims = hull.dims;
  assign_populated(out.grid.value, hull.value.size(), 0.0f);
  std::copy(hull.value.begin(), hull.value.end(), out.grid.value.begin());
  if (hull.value.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error("", "the hull has more voxels than an item buffer can name");
  std::vector<Eigen::Vector3d> eyes;
  for (const Camera& camera : cameras) eyes.push_back(camera.centre());
  // Every voxel that has been on the surface has an id, in the order it got there, for its normal and
  // its sums per camera, which the passes update only where they change.
  std::vector<std::int32_t> id;
  assign_populated(id, hull.value.size(), std::int32_t{-1});
  std::vector<Eigen::Vector3d> normal;
  std::vector<std::vector<Gathered>> per_camera(cameras.size());
  std::vector<std::size_t> surface = surface_voxels(out.grid), fresh = surface, renormal = surface;
  // Each surface voxel's judgement, by id, redone only where its normal or its sums changed (stale).
  std::vector<Consistency> judged;
  std::vector<unsigned char> stale;
  std::vector<std::size_t> carved;
  for (;;) {
    for (const std::size_t v : fresh) id[v] = static_cast<std::int32_t>(normal.size()), normal.emplace_back();
    parallel_for(renormal.size(), [&](std::size_t k) {
      normal[static_cast<std::size_t>(id[renormal[k]])] = voxel_normal(out.grid, renormal[k]);
    });
    parallel_for(views.size(), [&](std::size_t c) {
      per_camera[c].resize(normal.size());
      file(views[c], out.grid, fresh);
      if (out.iterations == 0) redraw(views[c], out.grid, surface);
      else if (mark_carved(views[c], out.grid, carved)) redraw(views[c], out.grid, near_dirty(views[c], out.grid));
      gather(views[c], id, per_camera[c]);
    });
    judged.resize(normal.size()), stale.resize(normal.size());
    for (const std::size_t v : renormal) stale[static_cast<std::size_t>(id[v])] = 1;
    for (const View& view : views)
      for (const std::size_t i : view.redrawn)
        if (view.item[i] >= 0 && view.core[i]) stale[static_cast<std::size_t>(id[static_cast<std::size_t>(view.item[i])])] = 1;
    parallel_for(surface.size(), [&](std::size_t s) {
      const std::size_t v = surface[s], k = static_cast<std::size_t>(id[v]);
      if (!stale[k]) return;
      judged[k] = consistency(per_camera, eyes, k, voxel_centre(out.grid, v), normal[k]);
      stale[k] = 0;
    });
    if (out.iterations == 0)
      out.threshold = std::max(options.threshold, options.relative * median_sigma(surface, id, judged, options));
    if (out.iterations == options.max_iterations) break;
    ++out.iterations;
    carved.clear();
    for (const std::size_t v : surface) {
      const Consistency& j = judged[static_cast<std::size_t>(id[v])];
      if (j.views >= options.min_views && j.sigma > out.threshold + options.adaptive * j.within) carved.push_back(v);
    }
    if (carved.empty()) {
      out.converged = true;
      break;
    }
    out.carved += static_cast<long>(carved.size());
    for (const std::size_t v : carved) out.grid.value[v] = 0;
    update_surface(out.grid, carved, id, surface, fresh, renormal);
  }
  // The last judgement was of the final surface: its means are the colours.
  assign_populated(out.colour, out.grid.value.size(), Eigen::Vector3f(Eigen::Vector3f::Zero()));
  out.surface = static_cast<long>(surface.size());
  for (std::size_t s = 0; s < surface.size(); ++s) {
    const Consistency& j = judged[static_cast<std::size_t>(id[surface[s]])];
    out.colour[surface[s]] = j.mean;
    out.unseen += j.views == 0;
  }
  if (out.grid.occupied() == 0) throw Error("", "every voxel was carved: the threshold is too low for these images");
  return out;
}

} // namespace gv
