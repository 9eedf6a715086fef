#include "libshared/surface_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv {

SurfaceView render_surface(const Camera& camera, const std::vector<Eigen::Vector3f>& positions,
                           const std::vector<Eigen::Vector3f>& colours,
                           const std::vector<std::array<int, 3>>& triangles) {
  const int W = camera.width, H = camera.height;
  SurfaceView view;
  view.colour = cv::Mat(H, W, CV_32FC3, cv::Scalar::all(0));
  view.covered = cv::Mat(H, W, CV_8U, cv::Scalar(0));
  std::vector<float> depth(static_cast<std::size_t>(W) * H, std::numeric_limits<float>::infinity());
  const std::size_t n = positions.size();
  std::vector<Eigen::Vector2d> xy(n);
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d X = positions[i].cast<double>();
    z[i] = camera.to_camera(X).z();
    if (z[i] > 0) xy[i] = camera.project(X);
  }
  for (const auto& t : triangles) {
    if (z[t[0]] <= 0 || z[t[1]] <= 0 || z[t[2]] <= 0) continue;
    const Eigen::Vector2d &a = xy[t[0]], &b = xy[t[1]], &c = xy[t[2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x(), b.x(), c.x()})))),
              x1 = std::min(W - 1, static_cast<int>(std::floor(std::max({a.x(), b.x(), c.x()})))),
              y0 = std::max(0, static_cast<int>(std::ceil(std::min({a.y(), b.y(), c.y()})))),
              y1 = std::min(H - 1, static_cast<int>(std::floor(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d p(x, y);
        auto edge = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
          return ((v - u).x() * (p - u).y() - (v - u).y() * (p - u).x()) / area;
        };
        const double wa = edge(b, c), wb = edge(c, a), wc = edge(a, b);
        if (wa < 0 || wb < 0 || wc < 0) continue;
        // Screen-space weights become perspective-correct through 1/z.
        Eigen::Vector3d w(wa / z[t[0]], wb / z[t[1]], wc / z[t[2]]);
        const double inverse_depth = w.sum();
        const float d = static_cast<float>(1 / inverse_depth);
        float& buffer = depth[static_cast<std::size_t>(y) * W + x];
        if (!(d < buffer)) continue;
        buffer = d;
        w /= inverse_depth;
        const Eigen::Vector3f wf = w.cast<float>();
        const Eigen::Vector3f rgb = wf[0] * colours[t[0]] + wf[1] * colours[t[1]] + wf[2] * colours[t[2]];
        view.colour.at<cv::Vec3f>(y, x) = cv::Vec3f(rgb.x(), rgb.y(), rgb.z());
        view.covered.at<unsigned char>(y, x) = 255;
      }
  }
  return view;
}

SurfaceView render_mesh(const Camera& camera, const Mesh& mesh) {
  std::vector<Eigen::Vector3f> positions, colours;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const auto& c = mesh.color(v);
    positions.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
    colours.emplace_back(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f);
  }
  std::vector<std::array<int, 3>> triangles;
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    std::size_t k = 0;
    for (auto v : mesh.fv_range(f)) t[k++] = v.idx();
    triangles.push_back(t);
  }
  return render_surface(camera, positions, colours, triangles);
}

double masked_psnr(const SurfaceView& view, const cv::Mat& photo, const cv::Mat& mask) {
  double sum = 0;
  long count = 0;
  for (int y = 0; y < photo.rows; ++y)
    for (int x = 0; x < photo.cols; ++x) {
      if (!mask.at<unsigned char>(y, x)) continue;
      const cv::Vec3b& bgr = photo.at<cv::Vec3b>(y, x);
      const cv::Vec3f& rgb = view.colour.at<cv::Vec3f>(y, x);
      for (int k = 0; k < 3; ++k) {
        double e = std::clamp(static_cast<double>(rgb[k]), 0.0, 1.0) - bgr[2 - k] / 255.0;
        sum += e * e;
      }
      ++count;
    }
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  const double mse = sum / (3.0 * static_cast<double>(count));
  return mse > 0 ? -10 * std::log10(mse) : std::numeric_limits<double>::infinity();
}

} // namespace gv
