// match_bench: gv-match's correspondence error against gv-synth's material coordinates, per class of pair,
// at 257² on the true surfaces, beside a peer run on the same pairs: rigid ICP (point to point, Kabsch,
// written here on Eigen: no ICP library is packaged for this build) followed, for every target pixel, by
// the nearest source pixel in (position, normal), normals weighted σx/σn. Rows: name, value, unit.
//
//   match_bench [all|self|rotated|consecutive|transition [LAMBDA]]
#include "bench/bench_rows.h"
#include "formats/geometry_image.h"
#include "tests/remesh/synth_frame.h"
#include "libshared/geometry_image_match.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace {

using namespace gv;

GeometryImage frame_image(const synth::Actor& actor, const std::string& motion, int frame,
                          const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  synth::Motion m = synth::make_motion(actor, motion, 1, 0);
  frame = frame < 0 ? static_cast<int>(m.poses.size()) + frame : frame;
  Mesh posed = synth::pose_mesh(actor, m.poses[static_cast<std::size_t>(frame)]);
  return remesh::testing::posed_image(std::move(posed), motion, 257, turn);
}

struct Figures {
  double mean, median, p95, max;
};

Figures errors(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b) {
  std::vector<double> e;
  for (std::size_t i = 0; i < a.size(); ++i) e.push_back(1000.0 * (a[i] - b[i]).cast<double>().norm());
  std::sort(e.begin(), e.end());
  double sum = 0;
  for (double x : e) sum += x;
  auto at = [&](double q) { return e[static_cast<std::size_t>(q * double(e.size() - 1))]; };
  return {sum / double(e.size()), at(0.5), at(0.95), e.back()};
}

// Points hashed in cubes of `cell`, for nearest-neighbour queries that widen ring by ring.
struct PointGrid {
  double cell;
  std::unordered_map<long long, std::vector<int>> cells;
  const std::vector<Eigen::Vector3d>& p;
  static long long key(long long x, long long y, long long z) { return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL); }
  PointGrid(const std::vector<Eigen::Vector3d>& points, double c) : cell(c), p(points) {
    for (std::size_t i = 0; i < p.size(); ++i) cells[key(std::llround(std::floor(p[i].x() / c)), std::llround(std::floor(p[i].y() / c)),
                                                         std::llround(std::floor(p[i].z() / c)))].push_back(static_cast<int>(i));
  }
  // The point minimising cost(i) among those within `rings` cells, the nearest cube first.
  template <class Cost> int best(const Eigen::Vector3d& q, int rings, Cost cost) const {
    const long long x = std::llround(std::floor(q.x() / cell)), y = std::llround(std::floor(q.y() / cell)), z = std::llround(std::floor(q.z() / cell));
    int found = -1;
    double least = 1e300;
    for (int r = 0; r <= rings; ++r) {
      for (long long a = x - r; a <= x + r; ++a)
        for (long long b = y - r; b <= y + r; ++b)
          for (long long c = z - r; c <= z + r; ++c) {
            if (std::max({std::llabs(a - x), std::llabs(b - y), std::llabs(c - z)}) != r) continue;
            auto it = cells.find(key(a, b, c));
            if (it == cells.end()) continue;
            for (int i : it->second)
              if (double e = cost(i); e < least) least = e, found = i;
          }
      if (found >= 0 && r >= 1) break;
    }
    return found;
  }
};

// The peer: rigid ICP of the source's pixels onto the target's, then per target pixel the nearest source
// pixel in (position, normal). Returns the source pixel of each target pixel.
std::vector<int> icp_nearest(const GeometryImage& source, const GeometryImage& target) {
  std::vector<Eigen::Vector3d> xs, xt;
  for (const auto& p : source.position) xs.push_back(p.cast<double>());
  for (const auto& p : target.position) xt.push_back(p.cast<double>());
  PointGrid grid(xt, 0.03);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  // Started from the centroids' offset: the clips of a transition stand metres apart.
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const auto& p : xt) t += p / double(xt.size());
  for (const auto& p : xs) t -= p / double(xs.size());
  for (int iteration = 0; iteration < 30; ++iteration) {
    Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
    for (std::size_t i = 0; i < xs.size(); i += 4) {
      Eigen::Vector3d a = R * xs[i] + t;
      int j = grid.best(a, 3, [&](int k) { return (xt[static_cast<std::size_t>(k)] - a).squaredNorm(); });
      if (j < 0) continue;
      pairs.emplace_back(a, xt[static_cast<std::size_t>(j)]);
      ca += a, cb += xt[static_cast<std::size_t>(j)];
    }
    ca /= double(pairs.size()), cb /= double(pairs.size());
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (const auto& [a, b] : pairs) H += (a - ca) * (b - cb).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    Eigen::Matrix3d dR = svd.matrixV() * D * svd.matrixU().transpose();
    R = dR * R;
    t = dR * (t - ca) + cb;
  }
  std::vector<Eigen::Vector3d> moved(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) moved[i] = R * xs[i] + t;
  PointGrid sgrid(moved, 0.03);
  const double w = 0.05 / 0.5; // σx/σn
  std::vector<int> out(xt.size());
  for (std::size_t j = 0; j < xt.size(); ++j) {
    const Eigen::Vector3d n = target.normal[j].cast<double>();
    out[j] = sgrid.best(xt[j], 3, [&](int k) {
      return (moved[static_cast<std::size_t>(k)] - xt[j]).squaredNorm() +
             w * w * (R * source.normal[static_cast<std::size_t>(k)].cast<double>() - n).squaredNorm();
    });
  }
  return out;
}

void report(const std::string& name, const Figures& f) {
  bench::row(name + "_mean", f.mean, "mm");
  bench::row(name + "_median", f.median, "mm");
  bench::row(name + "_p95", f.p95, "mm");
  bench::row(name + "_max", f.max, "mm");
}

match::MatchOptions options;

void pair(const std::string& name, const GeometryImage& source, const GeometryImage& target) {
  match::MatchReport r;
  bench::Clock clock;
  GeometryImage matched = match::match_images({source, "source"}, {target, "target"}, options, r);
  clock.report(name + "_match");
  const auto mt = vector_channels(target, "M");
  report(name + "_gvmatch", errors(vector_channels(matched, "M"), mt));
  bench::Clock peer_clock;
  const auto nearest = icp_nearest(source, target);
  peer_clock.report(name + "_icp");
  const auto ms = vector_channels(source, "M");
  std::vector<Eigen::Vector3f> peer(mt.size());
  for (std::size_t j = 0; j < peer.size(); ++j) peer[j] = nearest[j] >= 0 ? ms[static_cast<std::size_t>(nearest[j])] : Eigen::Vector3f::Zero();
  report(name + "_icp", errors(peer, mt));
  bench::row(name + "_flips", double(r.flips), "triangles");
}

} // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 && std::string(argv[1]) != "all" ? argv[1] : "";
  if (argc > 2) options.lambda = std::stod(argv[2]);
  synth::Actor actor = synth::make_actor(1, 0.015);
  const GeometryImage walk0 = frame_image(actor, "walk", 0);
  if (only.empty() || only == "self") pair("self", walk0, walk0);
  if (only.empty() || only == "rotated") {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    pair("rotated", walk0, frame_image(actor, "walk", 0, turn));
  }
  if (only.empty() || only == "consecutive") {
    pair("walk_1_onto_0", frame_image(actor, "walk", 1), walk0);
    pair("jog_1_onto_0", frame_image(actor, "jog", 1), frame_image(actor, "jog", 0));
  }
  if (only.empty() || only == "transition") pair("walk_end_onto_walkjog_start", frame_image(actor, "walk", -1), frame_image(actor, "walk-jog", 0));
  return 0;
}
