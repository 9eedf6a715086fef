#include "libshared/surface_view.h"

#include "libshared/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv {

SurfaceView render_surface(const Camera& camera, const std::vector<Eigen::Vector3f>& positions,
                           const std::vector<Eigen::Vector3f>& colours,
                           const std::vector<std::array<int, 3>>& triangles) {
  const std::size_t n = positions.size();
  std::vector<Eigen::Vector2d> xy(n, Eigen::Vector2d::Zero());
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d X = positions[i].cast<double>();
    z[i] = camera.to_camera(X).z();
    if (z[i] > 0) xy[i] = camera.project(X);
  }
  std::vector<bool> drawn(triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    drawn[f] = z[static_cast<std::size_t>(t[0])] > 0 && z[static_cast<std::size_t>(t[1])] > 0 && z[static_cast<std::size_t>(t[2])] > 0;
  }
  const Raster raster(camera.width, camera.height, std::move(xy), std::move(z), triangles, drawn);
  SurfaceView view;
  view.colour = cv::Mat(camera.height, camera.width, CV_32FC3, cv::Scalar::all(0));
  view.covered = cv::Mat(camera.height, camera.width, CV_8U, cv::Scalar(0));
  for (int y = 0; y < raster.height(); ++y)
    for (int x = 0; x < raster.width(); ++x) {
      const int f = raster.triangle(x, y);
      if (f < 0) continue;
      const auto& t = raster.corners(f);
      const Eigen::Vector3f w = raster.weights(x, y).cast<float>();
      const Eigen::Vector3f rgb = w[0] * colours[static_cast<std::size_t>(t[0])] + w[1] * colours[static_cast<std::size_t>(t[1])] +
                                  w[2] * colours[static_cast<std::size_t>(t[2])];
      view.colour.at<cv::Vec3f>(y, x) = cv::Vec3f(rgb.x(), rgb.y(), rgb.z());
      view.covered.at<unsigned char>(y, x) = 255;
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
