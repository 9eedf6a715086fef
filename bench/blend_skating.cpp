// blend_skating GRAPH.json [cameras.yaml]: foot skating where a motion graph's clips join. For every
// crossing (a cycle's end back to its start, a clip left for a transition, a transition's end into the
// clip it enters), the frames played through it, placed as the player places them (4 frames before, the
// transition, 4 after; 4 either side of a loop), and per foot each stance among them (the frames whose
// heel is within gv-graph's contact height, 1 cm for 1.75 m of height, of the lowest that foot gets in
// its clip):
// how far the heel's ground point slides from where it landed. One row per crossing: the worst stance.
#include "formats/motion_graph.h"
#include "formats/rig.h"
#include "libshared/floor_frame.h"
#include "libshared/root_placement.h"
#include "tools/gv-graph/clip_samples.h"
#include "tools/gv-graph/heel_strikes.h"
#include "tools/gv-graph/root_motion.h"

#include <cstdio>
#include <filesystem>
#include <map>

namespace {

namespace fs = std::filesystem;
using namespace gv;

struct Feet {
  std::array<graph::FootTrack, 2> tracks;
  std::vector<RootPose> root; // floor frame
  double height = 0;
  double floor[2] = {INFINITY, INFINITY}; // the lowest each foot gets in the clip: the floor it stands on
};

struct Played {
  const Feet* clip;
  int frame;
  Eigen::Isometry3d placement;
};

double worst_skate(const std::vector<Played>& played) {
  double worst = 0;
  for (int side = 0; side < 2; ++side) {
    bool in_stance = false;
    Eigen::Vector2d landed;
    for (const Played& p : played) {
      const auto f = static_cast<std::size_t>(p.frame);
      const bool down = p.clip->tracks[side].lowest[f] <= p.clip->floor[side] + graph::kContact * p.clip->height;
      const Eigen::Vector3d g(p.clip->tracks[side].ground[f].x(), p.clip->tracks[side].ground[f].y(), 0);
      const Eigen::Vector2d at = (p.placement * g).head<2>();
      if (down && !in_stance) landed = at;
      if (down) worst = std::max(worst, (at - landed).norm());
      in_stance = down;
    }
  }
  return worst;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: blend_skating GRAPH.json [cameras.yaml]\n");
    return 2;
  }
  try {
    const MotionGraph g = read_motion_graph(argv[1]);
    FloorFrame floor;
    if (argc > 2 && *argv[2]) {
      const Rig rig = read_rig(argv[2]);
      floor = FloorFrame::from_rig(rig.up, rig.floor);
    }
    std::map<std::string, Feet> feet;
    for (const auto* list : {&g.clips, &g.transitions})
      for (const MotionClip& c : *list) {
        const graph::ClipSamples samples =
            graph::read_clip_samples((fs::path(argv[1]).parent_path() / c.video).lexically_normal().string(), floor);
        Feet& f = feet[c.name];
        for (RootPose r : c.root) {
          r.position = floor.to_floor(r.position);
          f.root.push_back(r);
        }
        f.height = graph::body_height(samples);
        f.tracks = graph::foot_tracks(samples, f.root, f.height);
        for (int side = 0; side < 2; ++side)
          for (double low : f.tracks[side].lowest) f.floor[side] = std::min(f.floor[side], low);
      }
    // The frames of `a` up to f, then of `b` from g on, placed as the player does at the switch.
    auto through = [&](const std::string& a, int f, const std::string& b, int g_from, int b_frames) {
      std::vector<Played> out;
      const Feet &A = feet.at(a), &B = feet.at(b);
      for (int k = std::max(0, f - 4); k <= f; ++k) out.push_back({&A, k, Eigen::Isometry3d::Identity()});
      const Eigen::Isometry3d at_b = floor_pose(A.root[static_cast<std::size_t>(f)]) * step_after(A.root, f) *
                                     floor_pose(B.root[static_cast<std::size_t>(g_from)]).inverse();
      for (int k = g_from; k < std::min(g_from + b_frames, static_cast<int>(B.root.size())); ++k) out.push_back({&B, k, at_b});
      return out;
    };
    double all = 0;
    auto row = [&](const std::string& name, const std::vector<Played>& played) {
      const double s = worst_skate(played);
      all = std::max(all, s);
      std::printf("%s\t%.1f\tmm\n", name.c_str(), 1000 * s);
    };
    for (const MotionClip& c : g.clips)
      if (c.cyclic) row(c.name + ": end → start", through(c.name, c.frames - 1, c.name, 0, 5));
    for (const MotionClip& t : g.transitions) {
      // Into the transition, through it, and on into the clip it enters.
      std::vector<Played> played = through(t.from, t.leave.front(), t.name, 0, t.frames);
      const Eigen::Isometry3d at_x = played.back().placement;
      const Feet &X = feet.at(t.name), &B = feet.at(t.to);
      const int m = t.frames, b = t.enter.front();
      const Eigen::Isometry3d at_b = at_x * floor_pose(X.root[static_cast<std::size_t>(m) - 1]) * step_after(X.root, m - 1) *
                                     floor_pose(B.root[static_cast<std::size_t>(b)]).inverse();
      for (int k = b; k < std::min(b + 5, static_cast<int>(B.root.size())); ++k) played.push_back({&B, k, at_b});
      row(t.from + " → " + t.name + " → " + t.to, played);
    }
    std::printf("worst\t%.1f\tmm\n", 1000 * all);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "blend_skating: %s\n", e.what());
    return 1;
  }
}
