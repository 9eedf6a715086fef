#include "libshared/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gv {
namespace {

struct Projected {
  Eigen::Vector2d pixel;
  double inverse_depth = 0; // 1/z, affine in the image for a pinhole camera: perspective-correct depth
  bool valid = false;
};

void draw_triangle(const Projected& a, const Projected& b, const Projected& c, int width, int height,
                   std::vector<float>& depth) {
  const double area = (b.pixel - a.pixel).x() * (c.pixel - a.pixel).y() - (b.pixel - a.pixel).y() * (c.pixel - a.pixel).x();
  if (!(std::abs(area) > 1e-12)) return;
  const double lo_x = std::min({a.pixel.x(), b.pixel.x(), c.pixel.x()});
  const double hi_x = std::max({a.pixel.x(), b.pixel.x(), c.pixel.x()});
  const double lo_y = std::min({a.pixel.y(), b.pixel.y(), c.pixel.y()});
  const double hi_y = std::max({a.pixel.y(), b.pixel.y(), c.pixel.y()});
  if (hi_x < 0 || hi_y < 0 || lo_x > width - 1 || lo_y > height - 1) return;
  const int x0 = std::max(0, static_cast<int>(std::ceil(lo_x))), x1 = std::min(width - 1, static_cast<int>(std::floor(hi_x)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(lo_y))), y1 = std::min(height - 1, static_cast<int>(std::floor(hi_y)));
  // Barycentric weights of a pixel centre; a small slack keeps pixels on shared edges from falling
  // through both neighbours.
  const double slack = -1e-9;
  const double inv_area = 1 / area;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d p(x, y);
      const double wa = ((b.pixel - p).x() * (c.pixel - p).y() - (b.pixel - p).y() * (c.pixel - p).x()) * inv_area;
      const double wb = ((c.pixel - p).x() * (a.pixel - p).y() - (c.pixel - p).y() * (a.pixel - p).x()) * inv_area;
      const double wc = 1 - wa - wb;
      if (wa < slack || wb < slack || wc < slack) continue;
      const double inverse_depth = wa * a.inverse_depth + wb * b.inverse_depth + wc * c.inverse_depth;
      if (!(inverse_depth > 0)) continue;
      float& d = depth[static_cast<std::size_t>(y) * width + x];
      d = std::min(d, static_cast<float>(1 / inverse_depth));
    }
}

} // namespace

Visibility::Visibility(const Camera& camera, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F)
    : camera_(camera), width_(camera.width), height_(camera.height),
      depth_(static_cast<std::size_t>(std::max(0, camera.width)) * std::max(0, camera.height),
             std::numeric_limits<float>::infinity()) {
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()))
    throw std::invalid_argument("Visibility: a face names a vertex outside V");
  std::vector<Projected> projected(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Eigen::Vector3d X = V.row(i).transpose();
    const double z = camera.to_camera(X).z();
    Projected& p = projected[static_cast<std::size_t>(i)];
    p.valid = z > 1e-9 && std::isfinite(z);
    if (!p.valid) continue;
    p.pixel = camera.project(X);
    p.inverse_depth = 1 / z;
    p.valid = p.pixel.allFinite();
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Projected& a = projected[static_cast<std::size_t>(F(f, 0))];
    const Projected& b = projected[static_cast<std::size_t>(F(f, 1))];
    const Projected& c = projected[static_cast<std::size_t>(F(f, 2))];
    if (a.valid && b.valid && c.valid) draw_triangle(a, b, c, width_, height_, depth_);
  }
}

bool Visibility::visible(const Eigen::Vector3d& X, double tolerance) const {
  const double z = camera_.to_camera(X).z();
  if (!(z > 1e-9)) return false;
  const Eigen::Vector2d p = camera_.project(X);
  if (!(p.x() > -0.5 && p.y() > -0.5 && p.x() < width_ - 0.5 && p.y() < height_ - 0.5)) return false;
  const int x = std::clamp(static_cast<int>(std::lround(p.x())), 0, width_ - 1);
  const int y = std::clamp(static_cast<int>(std::lround(p.y())), 0, height_ - 1);
  return z <= depth(x, y) + tolerance;
}

} // namespace gv
