#include "tools/gv-graph/root_motion.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <cmath>
#include <numbers>

namespace gv::graph {
namespace {

// The trunk, as a fraction of the standing height: from the hips to below the armpits.
constexpr double kTrunkLow = 0.4, kTrunkHigh = 0.7;
// The trunk's half-width (the hips'), per metre of standing height: the root is the centre of what lies
// within it, so that the arms, and a leg kicked up into the band, move it little.
constexpr double kTrunkReach = 0.2 / 1.75;
// The sole and, above it, the ankle: the toes lie ahead of the ankle whatever the foot is doing.
constexpr double kSole = 0.03, kAnkleLow = 0.05, kAnkleHigh = 0.09;
// From the walking speed on (m/s), the walking direction is where the root goes; up to the standing speed
// (a root that shifts as the body sways or kicks), where the trunk faces.
constexpr double kStandingSpeed = 0.1, kWalkingSpeed = 0.5;
// A clip whose root travels this far (per metre of standing height) along its heading goes somewhere.
constexpr double kTravel = 0.25 / 1.75;

struct Band {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero(); // horizontal second moment about the centroid
  double area = 0;
};

// The surface between two heights; with `reach` > 0, only what lies within reach (horizontally) of its
// centroid, found again twice: a leg kicked up into the band, far from the trunk, drops out.
Band band(const FrameSamples& frame, double low, double high, double reach = 0) {
  Band b;
  const double inf = std::numeric_limits<double>::infinity();
  auto inside = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double r) {
    return p.z() >= low && p.z() < high && (p - centre).head<2>().squaredNorm() <= r * r;
  };
  for (int pass = 0; pass < (reach > 0 ? 3 : 1); ++pass) {
    const Eigen::Vector3d centre = b.centroid;
    const double r = pass == 0 ? inf : reach;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double area = 0;
    for (std::size_t i = 0; i < frame.point.size(); ++i) {
      const Eigen::Vector3d p = frame.point[i].cast<double>();
      if (!inside(p, centre, r)) continue;
      sum += frame.area[i] * p;
      area += frame.area[i];
    }
    if (area <= 0) break;
    b.centroid = sum / area;
    b.area = area;
  }
  if (b.area <= 0) return b;
  b.spread.setZero();
  double area = 0;
  for (std::size_t i = 0; i < frame.point.size(); ++i) {
    const Eigen::Vector3d p = frame.point[i].cast<double>();
    if (!inside(p, b.centroid, reach > 0 ? reach : inf)) continue;
    Eigen::Vector2d d = (p - b.centroid).head<2>();
    b.spread += frame.area[i] * d * d.transpose();
    area += frame.area[i];
  }
  if (area > 0) b.spread /= area;
  return b;
}

// How far, summed over the two feet, each foot's sole lies ahead of its ankle along `forward`: the feet
// are told apart by the side of the trunk they are on.
double toe_cue(const FrameSamples& frame, const Eigen::Vector3d& root, const Eigen::Vector2d& forward, double H) {
  const Eigen::Vector2d left(-forward.y(), forward.x());
  Eigen::Vector2d sole[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}, ankle[2] = {sole[0], sole[0]};
  double sole_area[2] = {0, 0}, ankle_area[2] = {0, 0};
  for (std::size_t i = 0; i < frame.point.size(); ++i) {
    const Eigen::Vector3d p = frame.point[i].cast<double>();
    const Eigen::Vector2d g = p.head<2>() - root.head<2>();
    const int side = g.dot(left) > 0 ? 0 : 1;
    if (p.z() < kSole * H) {
      sole[side] += frame.area[i] * g;
      sole_area[side] += frame.area[i];
    } else if (p.z() >= kAnkleLow * H && p.z() < kAnkleHigh * H) {
      ankle[side] += frame.area[i] * g;
      ankle_area[side] += frame.area[i];
    }
  }
  double cue = 0;
  for (int s = 0; s < 2; ++s)
    if (sole_area[s] > 0 && ankle_area[s] > 0) cue += (sole[s] / sole_area[s] - ankle[s] / ankle_area[s]).dot(forward);
  return cue;
}

// The trunk turns to and fro with every step (the pelvis and the swinging arms): the walking direction
// is its mean over a window as long as the motion's cycle, which that oscillation averages out of; one
// window after the other for a motion that changes from one cycle to another. Each window keeps its
// length at the ends of the clip, shifted inwards.
void smooth_headings(std::vector<RootPose>& root, const std::vector<int>& windows) {
  const int n = static_cast<int>(root.size());
  for (int window : windows) {
    window = std::clamp(window, 1, n);
    std::vector<double> sum(static_cast<std::size_t>(n) + 1, 0.0);
    for (int f = 0; f < n; ++f) sum[f + 1] = sum[f] + root[f].heading;
    for (int f = 0; f < n; ++f) {
      int first = std::clamp(f - window / 2, 0, n - window);
      root[f].heading = (sum[first + window] - sum[first]) / window;
    }
  }
}

// Where the body goes is where it faces (people walk forwards), and the root's travel over a cycle has
// no twist in it at all: at walking speed and above, the heading is the travel's direction over the
// window; standing, the trunk's; in between, a mix of the two weighed by the speed.
void follow_travel(std::vector<RootPose>& root, int window, double fps) {
  const int n = static_cast<int>(root.size());
  window = std::clamp(window, 1, n - 1);
  if (n < 2) return;
  std::vector<double> heading(root.size());
  for (int f = 0; f < n; ++f) {
    int first = std::clamp(f - window / 2, 0, n - 1 - window);
    Eigen::Vector2d travel = (root[first + window].position - root[first].position).head<2>();
    double speed = travel.norm() * fps / window;
    double w = std::clamp((speed - kStandingSpeed) / (kWalkingSpeed - kStandingSpeed), 0.0, 1.0);
    Eigen::Vector2d trunk(std::cos(root[f].heading), std::sin(root[f].heading));
    Eigen::Vector2d mix = (1 - w) * trunk;
    if (speed > 0) mix += w * travel / travel.norm();
    heading[f] = root[f].heading + std::remainder(std::atan2(mix.y(), mix.x()) - root[f].heading, 2 * std::numbers::pi);
  }
  for (int f = 0; f < n; ++f) root[f].heading = heading[f];
}

} // namespace

double body_height(const ClipSamples& clip) {
  std::vector<double> top;
  for (const FrameSamples& f : clip.frames) {
    double t = 0;
    for (const auto& p : f.point) t = std::max(t, static_cast<double>(p.z()));
    top.push_back(t);
  }
  std::nth_element(top.begin(), top.begin() + top.size() / 2, top.end());
  return top[top.size() / 2];
}

std::vector<RootPose> root_motion(const ClipSamples& clip, const std::vector<int>& windows) {
  const double H = body_height(clip);
  std::vector<RootPose> root;
  double toes = 0;   // toes ahead of the ankles, along the headings chosen so far, summed over frames
  double travel = 0; // the root's travel along those headings
  for (const FrameSamples& f : clip.frames) {
    Band trunk = band(f, kTrunkLow * H, kTrunkHigh * H);
    RootPose r;
    r.position = band(f, kTrunkLow * H, kTrunkHigh * H, kTrunkReach * H).centroid;
    // The trunk is wider across than deep: its major axis points to the side, the heading is a quarter
    // turn from it. Of the two equivalents (mod π), the one nearest the previous frame's.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(trunk.spread);
    Eigen::Vector2d side = eigen.eigenvectors().col(1);
    double heading = std::atan2(side.y(), side.x()) - std::numbers::pi / 2;
    if (!root.empty()) {
      double previous = root.back().heading;
      heading += std::numbers::pi * std::round((previous - heading) / std::numbers::pi);
    }
    r.heading = heading;
    const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
    double cue = toe_cue(f, r.position, forward, H);
    toes += cue;
    if (!root.empty()) travel += (r.position - root.back().position).head<2>().dot(forward);
    root.push_back(r);
  }
  // Which way the body faces: where it goes, in a clip that goes somewhere (people walk forwards); else
  // where its toes point, which needs the feet sampled finely enough to tell the toes from the heel.
  if (std::abs(travel) >= kTravel * H ? travel < 0 : toes < 0)
    for (RootPose& r : root) r.heading += std::numbers::pi;
  // One turn added or taken away for the whole clip, so that its first heading lies in (−π, π].
  double turns = std::round(root.front().heading / (2 * std::numbers::pi));
  for (RootPose& r : root) r.heading -= turns * 2 * std::numbers::pi;
  smooth_headings(root, windows);
  follow_travel(root, windows.front(), clip.fps);
  return root;
}

Eigen::Vector2d root_velocity(const std::vector<RootPose>& root, int f, double fps) {
  const int n = static_cast<int>(root.size());
  if (n < 2) return Eigen::Vector2d::Zero();
  int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
  Eigen::Vector2d d = (root[b].position - root[a].position).head<2>() * (fps / (b - a));
  double h = root[f].heading;
  return Eigen::Vector2d(std::cos(h) * d.x() + std::sin(h) * d.y(), -std::sin(h) * d.x() + std::cos(h) * d.y());
}

} // namespace gv::graph
