// match_picture SOURCE.exr TARGET.exr MATCHED.exr OUT.png: the README's picture of a match. Three views
// from the front, side by side: the source and the target, each painted with a checkerboard of its own
// material coordinates (8 cm squares of the actor's rest pose), and the matched source (the source's
// surface at the target's pixels) painted pixel by pixel with the *target's* squares. Where the match is
// right, the third view shows the squares on the same places of the body as the first.
#include "formats/geometry_image.h"
#include "libshared/error.h"
#include "libshared/surface_view.h"

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <iostream>

namespace {

using namespace gv;

std::vector<Eigen::Vector3f> painted(const GeometryImage& shape, const std::vector<Eigen::Vector3f>& material) {
  std::vector<Eigen::Vector3f> colour(material.size());
  const Eigen::Vector3f light = Eigen::Vector3f(1, 0.4f, 0.8f).normalized();
  for (std::size_t i = 0; i < material.size(); ++i) {
    const Eigen::Vector3f& m = material[i];
    const long parity = std::lround(std::floor(m.x() / 0.08f) + std::floor(m.y() / 0.08f) + std::floor(m.z() / 0.08f));
    const Eigen::Vector3f base = (parity & 1) ? Eigen::Vector3f(0.95f, 0.8f, 0.45f) : Eigen::Vector3f(0.15f, 0.3f, 0.75f);
    const float shade = 0.35f + 0.65f * std::max(0.0f, shape.normal[i].dot(light));
    colour[i] = shade * base;
  }
  return colour;
}

Camera front_camera(const GeometryImage& image) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : image.position) centre += p.cast<double>() / double(image.position.size());
  Camera c;
  c.width = 360, c.height = 560;
  c.K << 700, 0, 180, 0, 700, 280, 0, 0, 1;
  const Eigen::Vector3d eye = centre + Eigen::Vector3d(3.2, 0.6, 0.1);
  const Eigen::Vector3d z = (centre - eye).normalized(), y0(0, 0, -1);
  const Eigen::Vector3d x = y0.cross(z).normalized(), y = z.cross(x);
  c.R.row(0) = x.transpose(), c.R.row(1) = y.transpose(), c.R.row(2) = z.transpose();
  c.t = -c.R * eye;
  return c;
}

cv::Mat view(const GeometryImage& shape, const std::vector<Eigen::Vector3f>& colour) {
  MeshArrays surface = geometry_image_arrays(shape);
  surface.C.resize(static_cast<Eigen::Index>(colour.size()), 3);
  for (std::size_t i = 0; i < colour.size(); ++i) surface.C.row(static_cast<Eigen::Index>(i)) = colour[i].transpose();
  SurfaceView v = render_surface(front_camera(shape), surface);
  cv::Mat out(v.colour.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c)
      if (v.covered.at<unsigned char>(r, c)) {
        const auto rgb = v.colour.at<cv::Vec3f>(r, c);
        out.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<unsigned char>(255 * rgb[2]), cv::saturate_cast<unsigned char>(255 * rgb[1]),
                                            cv::saturate_cast<unsigned char>(255 * rgb[0]));
      }
  return out;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: match_picture SOURCE.exr TARGET.exr MATCHED.exr OUT.png\n";
    return 2;
  }
  try {
    const auto source = read_geometry_image(argv[1]), target = read_geometry_image(argv[2]), matched = read_geometry_image(argv[3]);
    for (const auto* g : {&source, &target})
      if (vector_channels(*g, "M").empty()) throw Error(g == &source ? argv[1] : argv[2], "no material coordinates");
    cv::Mat row;
    cv::hconcat(std::vector<cv::Mat>{view(source, painted(source, vector_channels(source, "M"))),
                                     view(target, painted(target, vector_channels(target, "M"))),
                                     view(matched, painted(matched, vector_channels(target, "M")))},
                row);
    if (!cv::imwrite(argv[4], row)) throw Error(argv[4], "cannot write");
  } catch (const Error& e) {
    std::cerr << "match_picture: " << e.file() << ": " << e.reason() << "\n";
    return 1;
  }
  return 0;
}
