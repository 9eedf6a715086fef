#include "libshared/visibility.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gv {
namespace {

// A centre on an edge shared by two triangles has a weight that may round just below zero in both: in a
// depth buffer a pinhole there would let a hidden point show through, and covering it twice costs nothing.
constexpr double kEdgeSlack = 1e-9;

Raster draw_mesh(const Camera& camera, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()))
    throw std::invalid_argument("Visibility: a face names a vertex outside V");
  const auto n = static_cast<std::size_t>(V.rows());
  std::vector<Eigen::Vector2d> pixel(n, Eigen::Vector2d::Zero());
  std::vector<double> depth(n, 0);
  std::vector<bool> valid(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d X = V.row(static_cast<Eigen::Index>(i)).transpose();
    depth[i] = camera.to_camera(X).z();
    if (!(depth[i] > 1e-9 && std::isfinite(depth[i]))) continue;
    pixel[i] = camera.project(X);
    valid[i] = pixel[i].allFinite();
  }
  std::vector<std::array<int, 3>> triangles(static_cast<std::size_t>(F.rows()));
  std::vector<bool> drawn(triangles.size());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    auto& t = triangles[static_cast<std::size_t>(f)];
    for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = F(f, k);
    drawn[static_cast<std::size_t>(f)] = valid[static_cast<std::size_t>(t[0])] && valid[static_cast<std::size_t>(t[1])] &&
                                         valid[static_cast<std::size_t>(t[2])];
  }
  return Raster(camera.width, camera.height, std::move(pixel), std::move(depth), std::move(triangles), drawn,
                kEdgeSlack);
}

} // namespace

Visibility::Visibility(const Camera& camera, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F)
    : camera_(camera), width_(camera.width), height_(camera.height), raster_(draw_mesh(camera, V, F)) {}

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
