#include "libshared/camera_colour.h"

#include "libshared/error.h"
#include "libshared/parallel_for.h"
#include "libshared/visibility.h"

#include <cmath>
#include <memory>
#include <algorithm>
#include <stdexcept>

namespace gv {
namespace {

// Bilinear BGR at a pixel position in [0, w−1] × [0, h−1], as RGB.
Eigen::Vector3d bilinear_rgb(const cv::Mat& image, const Eigen::Vector2d& p) {
  const int x0 = std::min(static_cast<int>(std::floor(p.x())), image.cols - 2);
  const int y0 = std::min(static_cast<int>(std::floor(p.y())), image.rows - 2);
  const double fx = p.x() - x0, fy = p.y() - y0;
  auto at = [&](int x, int y) {
    const cv::Vec3b& v = image.at<cv::Vec3b>(y, x);
    return Eigen::Vector3d(v[2], v[1], v[0]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

bool samplable(const cv::Mat& image, const Eigen::Vector2d& p) {
  return image.cols >= 2 && image.rows >= 2 && p.x() >= 0 && p.y() >= 0 && p.x() <= image.cols - 1 &&
         p.y() <= image.rows - 1;
}

} // namespace

CameraColour camera_colour(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images,
                           const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& Q,
                           const Eigen::MatrixX3d& N, const CameraColourOptions& options) {
  if (images.size() != cameras.size())
    throw std::invalid_argument("camera_colour: " + std::to_string(images.size()) + " images for " +
                                std::to_string(cameras.size()) + " cameras");
  if (Q.rows() != N.rows()) throw std::invalid_argument("camera_colour: Q and N differ in rows");
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const cv::Mat& image = images[c];
    if (image.empty()) continue;
    if (image.type() != CV_8UC3)
      throw Error("", "camera " + cameras[c].name + ": the image is not 8-bit with three channels");
    if (image.cols != cameras[c].width || image.rows != cameras[c].height)
      throw Error("", "camera " + cameras[c].name + ": the image is " + std::to_string(image.cols) + "x" +
                          std::to_string(image.rows) + ", the camera " + std::to_string(cameras[c].width) +
                          "x" + std::to_string(cameras[c].height));
  }

  std::vector<std::unique_ptr<Visibility>> views(cameras.size());
  parallel_for(cameras.size(), [&](std::size_t c) {
    if (static_cast<int>(c) != options.exclude && !images[c].empty())
      views[c] = std::make_unique<Visibility>(cameras[c], V, F);
  });
  std::vector<Eigen::Vector3d> centres;
  for (const Camera& camera : cameras) centres.push_back(camera.centre());

  CameraColour out;
  out.colour.assign(static_cast<std::size_t>(Q.rows()), Eigen::Vector3f::Zero());
  out.seen.assign(static_cast<std::size_t>(Q.rows()), 0);
  parallel_for(static_cast<std::size_t>(Q.rows()), [&](std::size_t i) {
    const Eigen::Vector3d x = Q.row(static_cast<Eigen::Index>(i)).transpose();
    const Eigen::Vector3d n = N.row(static_cast<Eigen::Index>(i)).transpose();
    const double length = n.norm();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight = 0;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!views[c]) continue;
      const Eigen::Vector3d to_camera = centres[c] - x;
      const double w = length > 0 ? std::max(0.0, n.dot(to_camera) / (length * to_camera.norm())) : 1.0;
      if (!(w > 0) || !views[c]->visible(x, options.depth_tolerance)) continue;
      const Eigen::Vector2d p = cameras[c].project(x);
      if (!samplable(images[c], p)) continue;
      sum += w * bilinear_rgb(images[c], p);
      weight += w;
    }
    if (weight > 0) {
      out.colour[i] = (sum / (255 * weight)).cast<float>();
      out.seen[i] = 1;
    }
  });
  return out;
}

} // namespace gv
