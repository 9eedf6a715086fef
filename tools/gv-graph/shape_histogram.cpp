#include "tools/gv-graph/shape_histogram.h"

#include <cmath>
#include <numbers>

namespace gv::graph {

ShapeHistogram shape_histogram(const FrameSamples& frame, const RootPose& root) {
  ShapeHistogram h(static_cast<std::size_t>(kRadiusBins) * kAngleBins * kHeightBins, 0.0f);
  const double c = std::cos(root.heading), s = std::sin(root.heading);
  double total = 0;
  // Linear weights between the two nearest bin centres along an axis; the angle wraps, radius and
  // height are clamped to their last bins.
  auto spread = [](double x, int bins, bool wraps, int& low, double& w_high) {
    double u = x - 0.5;
    low = static_cast<int>(std::floor(u));
    w_high = u - low;
    if (wraps) return;
    if (low < 0) low = 0, w_high = 0;
    if (low >= bins - 1) low = bins - 1, w_high = 0;
  };
  for (std::size_t i = 0; i < frame.point.size(); ++i) {
    const Eigen::Vector3d p = frame.point[i].cast<double>();
    double dx = p.x() - root.position.x(), dy = p.y() - root.position.y();
    double forward = c * dx + s * dy, left = -s * dx + c * dy;
    double radius = std::hypot(forward, left) / kRadiusBin;
    double angle = (std::atan2(left, forward) + std::numbers::pi) / (2 * std::numbers::pi) * kAngleBins;
    double height = p.z() / kHeightBin;
    int r0, a0, z0;
    double wr, wa, wz;
    spread(radius, kRadiusBins, false, r0, wr);
    spread(angle, kAngleBins, true, a0, wa);
    spread(height, kHeightBins, false, z0, wz);
    const double area = frame.area[i];
    total += area;
    for (int dr = 0; dr < 2; ++dr)
      for (int da = 0; da < 2; ++da)
        for (int dz = 0; dz < 2; ++dz) {
          double w = (dr ? wr : 1 - wr) * (da ? wa : 1 - wa) * (dz ? wz : 1 - wz);
          if (w == 0) continue;
          int r = std::min(r0 + dr, kRadiusBins - 1), z = std::min(z0 + dz, kHeightBins - 1);
          int a = ((a0 + da) % kAngleBins + kAngleBins) % kAngleBins;
          h[(static_cast<std::size_t>(r) * kAngleBins + a) * kHeightBins + z] += static_cast<float>(w * area);
        }
  }
  if (total > 0)
    for (float& b : h) b = static_cast<float>(b / total);
  return h;
}

double shape_distance(const ShapeHistogram& a, const ShapeHistogram& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(static_cast<double>(a[i]) - b[i]);
  return 0.5 * sum;
}

double frame_distance(const FrameDescriptor& a, const FrameDescriptor& b) {
  return shape_distance(a.shape, b.shape) + kVelocityWeight * (a.velocity - b.velocity).norm();
}

} // namespace gv::graph
