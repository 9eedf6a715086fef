#include "libshared/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gv {
namespace {

double twice_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Screen-space barycentric weights of p; the drawing loop and weights() share this one expression, so a
// pixel's weights are the very numbers that admitted it.
std::array<double, 3> screen_weights(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                     double area, const Eigen::Vector2d& p) {
  const double w0 = ((b - p).x() * (c - p).y() - (b - p).y() * (c - p).x()) / area;
  const double w1 = ((c - p).x() * (a - p).y() - (c - p).y() * (a - p).x()) / area;
  return {w0, w1, 1 - w0 - w1};
}

} // namespace

Raster::Raster(int width, int height, std::vector<Eigen::Vector2d> pixel, std::vector<double> depth,
               std::vector<std::array<int, 3>> triangles, const std::vector<bool>& drawn, double slack)
    : width_(std::max(0, width)), height_(std::max(0, height)), pixel_(std::move(pixel)),
      corner_depth_(std::move(depth)), triangles_(std::move(triangles)),
      depth_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), std::numeric_limits<float>::infinity()),
      triangle_(depth_.size(), -1) {
  if (pixel_.size() != corner_depth_.size()) throw std::invalid_argument("Raster: pixel and depth differ in length");
  if (!drawn.empty() && drawn.size() != triangles_.size())
    throw std::invalid_argument("Raster: drawn is neither empty nor one flag a triangle");
  const long corners = static_cast<long>(pixel_.size());
  for (const auto& t : triangles_)
    for (int k : t)
      if (k < 0 || k >= corners) throw std::invalid_argument("Raster: a triangle names a corner outside the vertices");
  for (std::size_t f = 0; f < triangles_.size(); ++f)
    if (drawn.empty() || drawn[f]) draw(static_cast<int>(f), slack);
}

void Raster::draw(int f, double slack) {
  const auto& t = triangles_[static_cast<std::size_t>(f)];
  const Eigen::Vector2d &a = pixel_[static_cast<std::size_t>(t[0])], &b = pixel_[static_cast<std::size_t>(t[1])],
                        &c = pixel_[static_cast<std::size_t>(t[2])];
  const double za = corner_depth_[static_cast<std::size_t>(t[0])], zb = corner_depth_[static_cast<std::size_t>(t[1])],
               zc = corner_depth_[static_cast<std::size_t>(t[2])];
  const double area = twice_area(a, b, c);
  if (!(std::abs(area) >= 1e-12)) return;
  const double lo_x = std::min({a.x(), b.x(), c.x()}), hi_x = std::max({a.x(), b.x(), c.x()});
  const double lo_y = std::min({a.y(), b.y(), c.y()}), hi_y = std::max({a.y(), b.y(), c.y()});
  if (!(hi_x >= 0 && hi_y >= 0 && lo_x <= width_ - 1 && lo_y <= height_ - 1)) return;
  // Clamped before the conversion, so a corner far outside the image cannot overflow an int.
  const int x0 = static_cast<int>(std::max(0.0, std::ceil(lo_x))), x1 = static_cast<int>(std::min(width_ - 1.0, std::floor(hi_x)));
  const int y0 = static_cast<int>(std::max(0.0, std::ceil(lo_y))), y1 = static_cast<int>(std::min(height_ - 1.0, std::floor(hi_y)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const auto w = screen_weights(a, b, c, area, Eigen::Vector2d(x, y));
      if (w[0] < -slack || w[1] < -slack || w[2] < -slack) continue;
      const double inverse_depth = w[0] / za + w[1] / zb + w[2] / zc;
      if (!(inverse_depth > 0)) continue;
      const float z = static_cast<float>(1 / inverse_depth);
      const std::size_t i = at(x, y);
      if (z < depth_[i]) {
        depth_[i] = z;
        triangle_[i] = f;
      }
    }
}

Eigen::Vector3d Raster::weights(int x, int y) const {
  const auto& t = triangles_[static_cast<std::size_t>(triangle(x, y))];
  const Eigen::Vector2d &a = pixel_[static_cast<std::size_t>(t[0])], &b = pixel_[static_cast<std::size_t>(t[1])],
                        &c = pixel_[static_cast<std::size_t>(t[2])];
  const auto w = screen_weights(a, b, c, twice_area(a, b, c), Eigen::Vector2d(x, y));
  // Screen-space weights become perspective-correct through 1/z.
  Eigen::Vector3d v(w[0] / corner_depth_[static_cast<std::size_t>(t[0])], w[1] / corner_depth_[static_cast<std::size_t>(t[1])],
                    w[2] / corner_depth_[static_cast<std::size_t>(t[2])]);
  const double inverse_depth = v[0] + v[1] + v[2];
  return v / inverse_depth;
}

} // namespace gv
