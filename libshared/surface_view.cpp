#include "libshared/surface_view.h"

#include "libshared/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv {

SurfaceView render_surface(const Camera& camera, const MeshArrays& mesh) {
  const std::size_t n = static_cast<std::size_t>(mesh.V.rows());
  std::vector<Eigen::Vector2d> xy(n, Eigen::Vector2d::Zero());
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d X = mesh.V.row(static_cast<Eigen::Index>(i)).transpose().cast<float>().cast<double>();
    z[i] = camera.to_camera(X).z();
    if (z[i] > 0) xy[i] = camera.project(X);
  }
  std::vector<std::array<int, 3>> triangles(static_cast<std::size_t>(mesh.F.rows()));
  std::vector<bool> drawn(triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    auto& t = triangles[f];
    for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = mesh.F(static_cast<Eigen::Index>(f), k);
    drawn[f] = z[static_cast<std::size_t>(t[0])] > 0 && z[static_cast<std::size_t>(t[1])] > 0 && z[static_cast<std::size_t>(t[2])] > 0;
  }
  const Raster raster(camera.width, camera.height, std::move(xy), std::move(z), std::move(triangles), drawn);
  SurfaceView view;
  view.colour = cv::Mat(camera.height, camera.width, CV_32FC3, cv::Scalar::all(0));
  view.covered = cv::Mat(camera.height, camera.width, CV_8U, cv::Scalar(0));
  for (int y = 0; y < raster.height(); ++y)
    for (int x = 0; x < raster.width(); ++x) {
      const int f = raster.triangle(x, y);
      if (f < 0) continue;
      const auto& t = raster.corners(f);
      const Eigen::Vector3f w = raster.weights(x, y).cast<float>();
      const Eigen::Vector3f rgb = w[0] * mesh.C.row(t[0]).transpose() + w[1] * mesh.C.row(t[1]).transpose() +
                                  w[2] * mesh.C.row(t[2]).transpose();
      view.colour.at<cv::Vec3f>(y, x) = cv::Vec3f(rgb.x(), rgb.y(), rgb.z());
      view.covered.at<unsigned char>(y, x) = 255;
    }
  return view;
}

SurfaceView render_mesh(const Camera& camera, const Mesh& mesh) { return render_surface(camera, mesh_arrays(mesh)); }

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
