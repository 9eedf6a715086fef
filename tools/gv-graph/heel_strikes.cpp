#include "tools/gv-graph/heel_strikes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv::graph {
namespace {

// Below the knee, as a fraction of the standing height.
constexpr double kFootRegion = 0.12;
// A foot's height and its heel's length, per metre of standing height.
constexpr double kFootHeight = 0.08 / 1.75, kHeelLength = 0.05 / 1.75;

} // namespace

std::array<FootTrack, 2> foot_tracks(const ClipSamples& clip, const std::vector<RootPose>& root, double height) {
  std::array<FootTrack, 2> feet;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const FrameSamples& frame = clip.frames[f];
    const Eigen::Vector2d left(-std::sin(root[f].heading), std::cos(root[f].heading));
    double lowest[2] = {inf, inf};
    for (std::size_t i = 0; i < frame.point.size(); ++i) {
      const Eigen::Vector3f& p = frame.point[i];
      if (p.z() >= kFootRegion * height) continue;
      int side = (p.head<2>().cast<double>() - root[f].position.head<2>()).dot(left) > 0 ? 0 : 1;
      lowest[side] = std::min(lowest[side], static_cast<double>(p.z()));
    }
    const Eigen::Vector2d forward(std::cos(root[f].heading), std::sin(root[f].heading));
    for (int side = 0; side < 2; ++side) {
      // The foot: its surface within a foot's height of its lowest point; the heel: the rear of it.
      auto on_foot = [&](const Eigen::Vector3f& p) {
        if (p.z() > lowest[side] + kFootHeight * height) return false;
        int s = (p.head<2>().cast<double>() - root[f].position.head<2>()).dot(left) > 0 ? 0 : 1;
        return s == side;
      };
      double rear = inf;
      for (const Eigen::Vector3f& p : frame.point)
        if (on_foot(p)) rear = std::min(rear, p.head<2>().cast<double>().dot(forward));
      double heel = inf;
      Eigen::Vector2d ground = Eigen::Vector2d::Zero();
      double area = 0;
      for (std::size_t i = 0; i < frame.point.size(); ++i) {
        const Eigen::Vector3f& p = frame.point[i];
        if (!on_foot(p) || p.head<2>().cast<double>().dot(forward) > rear + kHeelLength * height) continue;
        heel = std::min(heel, static_cast<double>(p.z()));
        ground += frame.area[i] * p.head<2>().cast<double>();
        area += frame.area[i];
      }
      feet[side].lowest.push_back(heel);
      feet[side].ground.push_back(area > 0 ? Eigen::Vector2d(ground / area) : Eigen::Vector2d::Zero());
    }
  }
  return feet;
}

std::array<std::vector<int>, 2> heel_strikes(const std::array<FootTrack, 2>& feet, int cycle_end, double height) {
  std::array<std::vector<int>, 2> strikes;
  for (int side = 0; side < 2; ++side) {
    const std::vector<double>& z = feet[side].lowest;
    const double floor = *std::min_element(z.begin(), z.end());
    const int n = static_cast<int>(z.size());
    auto down = [&](int f) { return z[f] <= floor + kContact * height; };
    for (int f = 0; f < n; ++f) {
      int before = f > 0 ? f - 1 : cycle_end;
      if (before < 0 || f > std::max(cycle_end, n - 1)) continue;
      if (down(f) && !down(before)) strikes[side].push_back(f);
    }
  }
  return strikes;
}

} // namespace gv::graph
