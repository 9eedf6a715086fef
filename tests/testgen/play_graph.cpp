// gv-testgen play-graph N FRAMES DIR: a motion graph for gv-play in DIR (graph.json and one geometry
// video per clip and transition, N² pixels): cyclic idle, walk and jog clips of FRAMES frames at 0, 0.8
// and 2 m/s along +x, and the transitions idle→walk, walk→idle, walk→jog, jog→walk whose speed changes
// linearly over FRAMES frames. The body is an ellipsoid of a person's size whose two bumps go round once
// per cycle; the root moves with it, so the graph's root motion and the geometry agree.
#include "tests/testgen/testgen.h"

#include "formats/geometry_video.h"
#include "formats/motion_graph.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

namespace {

constexpr double pi = std::numbers::pi;
constexpr double fps = 25;

// The body with its root at x along +x, the bumps at phase (0..1 per cycle).
gv::GeometryImage body(int N, double x, double phase) {
  gv::GeometryImage g;
  g.size = N;
  Eigen::Vector3d axes(0.25, 0.18, 0.85);
  Eigen::Vector3d bump[2] = {Eigen::Vector3d(std::cos(2 * pi * phase), std::sin(2 * pi * phase), 0.3).normalized(),
                             Eigen::Vector3d(-0.2, std::cos(2 * pi * phase), std::sin(2 * pi * phase)).normalized()};
  for (int i = 0; i < N * N; ++i) {
    int m = gv::octahedral_mirror(i, N);
    if (m < i || (i != 0 && (i == N - 1 || i == (N - 1) * N || i == N * N - 1))) {
      // Mirrored border pixels are one point: the very same bits.
      int same = m < i ? m : 0;
      g.position.push_back(g.position[same]);
      g.colour.push_back(g.colour[same]);
      continue;
    }
    Eigen::Vector3d d = gv::octahedral_direction(i / N, i % N, N);
    double r = 1;
    for (const auto& b : bump) r += 0.12 * std::exp(-(d - b).squaredNorm() / 0.08);
    g.position.push_back((Eigen::Vector3d(x, 0, 0.95) + r * axes.cwiseProduct(d)).cast<float>());
    double stripes = 0.5 + 0.5 * std::sin(8 * std::asin(std::clamp(d.z(), -1.0, 1.0)));
    g.colour.push_back(Eigen::Vector3f(0.2f + 0.7f * static_cast<float>(stripes), 0.5f, d.x() > 0 ? 0.8f : 0.3f));
  }
  return g;
}

// Writes one clip whose speed goes from v0 to v1 (m/s) over its frames; returns its graph entry.
gv::MotionClip write_clip(const std::filesystem::path& dir, const std::string& name, int N, int frames, double v0,
                          double v1) {
  gv::MotionClip c;
  c.name = name;
  c.video = name + ".avi";
  c.frames = frames;
  std::vector<gv::GeometryImage> images;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  double x = 0;
  for (int f = 0; f < frames; ++f) {
    gv::RootPose r;
    r.position = Eigen::Vector3d(x, 0, 0.95);
    c.root.push_back(r);
    images.push_back(body(N, x, static_cast<double>(f) / frames));
    for (const auto& p : images.back().position) {
      lo = lo.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
    }
    double s = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0;
    x += (v0 + (v1 - v0) * s) / fps;
  }
  std::string path = (dir / c.video).string();
  gv::GeometryVideoHeader h = gv::geometry_video_quantisation(lo, hi, false, path);
  h.size = N;
  h.level = images.front().level();
  h.fps = fps;
  h.frames = frames;
  gv::GeometryVideoWriter writer(path, h);
  for (const auto& g : images) writer.add(g, name);
  writer.finish();
  return c;
}

int play_graph(const std::vector<std::string>& args) {
  if (args.size() != 3) throw gv::UsageError("play-graph N FRAMES DIR");
  int N = 0, frames = 0;
  try {
    N = std::stoi(args[0]);
    frames = std::stoi(args[1]);
  } catch (const std::exception&) {
    throw gv::UsageError("play-graph: N and FRAMES must be numbers");
  }
  if (N < 3 || frames < 4) throw gv::UsageError("play-graph: N ≥ 3 and FRAMES ≥ 4");
  std::filesystem::path dir = args[2];
  std::filesystem::create_directories(dir);
  gv::MotionGraph graph;
  graph.fps = fps;
  const std::pair<const char*, double> clips[] = {{"idle", 0.0}, {"walk", 0.8}, {"jog", 2.0}};
  for (const auto& [name, speed] : clips) {
    gv::MotionClip c = write_clip(dir, name, N, frames, speed, speed);
    c.cyclic = true;
    c.leave = {0, frames / 2};
    c.enter = {0, frames / 2};
    graph.clips.push_back(c);
  }
  const std::pair<int, int> links[] = {{0, 1}, {1, 0}, {1, 2}, {2, 1}};
  for (const auto& [from, to] : links) {
    std::string name = std::string(clips[from].first) + "-" + clips[to].first;
    gv::MotionClip t = write_clip(dir, name, N, frames, clips[from].second, clips[to].second);
    t.from = clips[from].first;
    t.to = clips[to].first;
    t.leave = {frames / 2};
    t.enter = {0};
    graph.transitions.push_back(t);
  }
  gv::write_motion_graph(graph, (dir / "graph.json").string());
  return 0;
}

GV_TESTGEN("play-graph", "N FRAMES DIR", play_graph);

} // namespace
