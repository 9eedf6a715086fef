// gv-graph's stages on gv-synth's actor, against gv-synth's truth (the true heel strikes, root and
// heading of every frame): the clips are the true surfaces resampled into geometry videos
// (synth_clip.h), so what is measured is gv-graph's, not the reconstruction's. 65² frames keep each
// clip to a few seconds.
#include "tests/graph/synth_clip.h"
#include "tests/scratch_dir.h"
#include "tools/gv-graph/graph.h"
#include "tools/gv-graph/heel_strikes.h"
#include "tools/gv-graph/root_motion.h"
#include "tools/gv-graph/shape_histogram.h"

#include "formats/motion_graph.h"
#include "libshared/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>

namespace gv::graph {
namespace {

namespace fs = std::filesystem;

const testing::SynthStudio& studio() {
  static const testing::SynthStudio s = testing::synth_studio(1, 0.025);
  return s;
}

fs::path scratch() {
  static const fs::path dir = gv::test::scratch_dir("graph-test");
  return dir;
}

// The motion filmed once per test binary into DIR/<name>.avi (frames = 0: its natural length).
const synth::Motion& filmed(const std::string& name, int frames = 0, const std::string& file = "") {
  static std::map<std::string, synth::Motion> done;
  std::string key = file.empty() ? name : file;
  auto it = done.find(key);
  if (it != done.end()) return it->second;
  synth::Motion m = synth::make_motion(studio().actor, name, 1, frames);
  testing::write_synth_clip(studio(), m, 65, (scratch() / (key + ".avi")).string());
  return done[key] = m;
}

// How the strikes found compare with the truth: strikes of the truth with one of the same foot within
// a frame, of all the truth's, and strikes found with none in the truth within a frame.
struct StrikeScore {
  int matched = 0, truth = 0, extra = 0;
};

StrikeScore score(const std::array<std::vector<int>, 2>& found, const std::array<std::vector<int>, 2>& truth) {
  StrikeScore s;
  auto near = [](const std::vector<int>& v, int f) {
    for (int g : v)
      if (std::abs(g - f) <= 1) return true;
    return false;
  };
  for (int side = 0; side < 2; ++side) {
    for (int f : truth[side]) s.matched += near(found[side], f), ++s.truth;
    for (int f : found[side]) s.extra += !near(truth[side], f);
  }
  return s;
}

// The root's ground position against the truth's pelvis, once the clip's mean offset between the two
// (where on the body each puts the root) is taken out, and the heading, both at their worst over the clip.
struct RootScore {
  double position = 0, heading = 0; // metres, degrees
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};

RootScore score(const std::vector<RootPose>& root, const synth::Motion& truth) {
  RootScore s;
  const int n = static_cast<int>(root.size());
  for (int f = 0; f < n; ++f) s.offset += (root[f].position - truth.poses[f].root).head<2>() / n;
  for (int f = 0; f < n; ++f) {
    s.position = std::max(s.position, ((root[f].position - truth.poses[f].root).head<2>() - s.offset).norm());
    double d = std::remainder(root[f].heading - truth.poses[f].heading, 2 * std::numbers::pi);
    s.heading = std::max(s.heading, std::abs(d) * 180 / std::numbers::pi);
  }
  return s;
}

MotionGraph graph_of(const std::vector<std::string>& names, const std::vector<std::string>& one_shot = {}) {
  GraphOptions o;
  for (const auto& n : names) o.inputs.push_back((scratch() / (n + ".avi")).string());
  o.output = (scratch() / "graph.json").string();
  o.one_shot = one_shot;
  return build_motion_graph(o);
}

const MotionClip& entry(const MotionGraph& g, const std::string& name) {
  for (const auto* list : {&g.clips, &g.transitions})
    for (const MotionClip& c : *list)
      if (c.name == name) return c;
  throw Error("", "no " + name);
}

// Walk, jog and the transition between them, each one clip of gv-synth's: the cycles are the whole clips,
// every true strike is found within a frame, the root within 2 cm and the heading within 3°. Measured:
// strikes 7 of 7 within a frame, none extra; root within 0.30 cm (walk), 0.56 cm (jog), 0.50 cm
// (walk-jog) once each clip's mean offset from gv-synth's pelvis is taken out (the offsets: 0.4, 0.3 and
// 0.5 cm); heading within 0.23°, 0.29°, 0.56°.
TEST(Graph, WalkJogAgainstTheTruth) {
  std::map<std::string, const synth::Motion*> truth;
  for (std::string n : {"walk", "jog", "walk-jog"}) truth[n] = &filmed(n);
  MotionGraph g = graph_of({"walk", "jog", "walk-jog"});
  StrikeScore strikes;
  for (std::string n : {"walk", "jog", "walk-jog"}) {
    const MotionClip& c = entry(g, n);
    const synth::Motion& m = *truth[n];
    if (m.cycle) {
      EXPECT_EQ(c.measured.cycle_start, 0) << n;
      EXPECT_EQ(c.measured.cycle_end, m.cycle - 1) << n;
    }
    StrikeScore s = score({c.measured.heel_strikes[0], c.measured.heel_strikes[1]}, m.heel_strikes);
    strikes.matched += s.matched, strikes.truth += s.truth, strikes.extra += s.extra;
    RootScore r = score(c.root, m);
    std::printf("%s: strikes %d of %d within a frame, %d extra; root within %.2f cm (offset %.2f %.2f cm), "
                "heading within %.2f°\n", n.c_str(), s.matched, s.truth, s.extra, 100 * r.position,
                100 * r.offset.x(), 100 * r.offset.y(), r.heading);
    EXPECT_LE(r.position, 0.02) << n;
    EXPECT_LE(r.heading, 3.0) << n;
  }
  EXPECT_GE(strikes.matched, 0.95 * strikes.truth);
  EXPECT_EQ(strikes.extra, 0);
  const MotionClip& t = entry(g, "walk-jog");
  EXPECT_EQ(t.from, "walk");
  EXPECT_EQ(t.to, "jog");
  // gv-synth starts the transition at the walk's phase 0, so the walk is left at its last frame; its phase
  // runs at a rate easing from the walk's to the jog's, so that one frame after its last (frame 32) it is
  // at 32/walk + 16·(1/jog − 1/walk) cycles: the jog is entered at that phase.
  const double walk = truth["walk"]->cycle, jog = truth["jog"]->cycle;
  double phase = 32 / walk + 16 * (1 / jog - 1 / walk);
  EXPECT_EQ(t.leave, std::vector<int>{truth["walk"]->cycle - 1});
  EXPECT_NEAR(t.enter[0], (phase - std::floor(phase)) * jog, 1);
}

// A walk filmed for longer than its cycle: the cycle is found inside it, one cycle long, and replaying
// it end to end moves the root on as the clip itself does.
TEST(Graph, CycleInsideALongerWalk) {
  const synth::Motion& m = filmed("walk", 40, "walk-long");
  MotionGraph g = graph_of({"walk-long"});
  const MotionClip& c = entry(g, "walk-long");
  std::printf("cycle %d..%d of %d frames (true cycle %d), loop %.4f, step %.4f\n", c.measured.cycle_start,
              c.measured.cycle_end, c.frames, m.cycle, c.measured.cycle_distance, c.measured.step_distance);
  EXPECT_EQ(c.measured.cycle_end - c.measured.cycle_start + 1, m.cycle);
  EXPECT_LT(c.measured.cycle_distance, 0.5 * c.measured.step_distance);
  // Frame end+1 is frame start moved on by one cycle: the root poses say the same, within 2 cm.
  const int s = c.measured.cycle_start, e = c.measured.cycle_end;
  if (e + 1 < c.frames) {
    Eigen::Vector3d moved = c.root[e + 1].position - c.root[s].position;
    EXPECT_NEAR(moved.x(), m.cycle_displacement.x(), 0.02);
    EXPECT_NEAR(moved.y(), 0, 0.02);
  }
}

// Idle (no strikes) and a kick as a one-shot move: the kick leaves and re-enters the idle. The idle's
// root within 2 cm and heading within 3° (measured 0.05 cm, 1.30°); the kick's root within 2 cm (measured 1.27 cm) and heading
// within 4° (measured 3.23°: the kicking leg and the arms flung out turn the trunk's shape).
TEST(Graph, IdleAndKick) {
  const synth::Motion& idle_truth = filmed("idle");
  const synth::Motion& kick = filmed("kick");
  MotionGraph g = graph_of({"idle", "kick"}, {"kick"});
  ASSERT_EQ(g.clips.size(), 1u);
  const MotionClip& idle = entry(g, "idle");
  EXPECT_TRUE(idle.measured.heel_strikes[0].empty());
  EXPECT_TRUE(idle.measured.heel_strikes[1].empty());
  EXPECT_EQ(idle.measured.cycle_end - idle.measured.cycle_start + 1, idle_truth.cycle);
  RootScore standing = score(idle.root, idle_truth);
  std::printf("idle: root within %.2f cm, heading within %.2f°\n", 100 * standing.position, standing.heading);
  EXPECT_LE(standing.position, 0.02);
  EXPECT_LE(standing.heading, 3.0);
  const MotionClip& k = entry(g, "kick");
  EXPECT_EQ(k.from, "idle");
  EXPECT_EQ(k.to, "idle");
  RootScore r = score(k.root, kick);
  std::printf("kick: root within %.2f cm, heading within %.2f°, leaves idle after %d (%.3f), enters at %d (%.3f)\n",
              100 * r.position, r.heading, k.leave[0], k.measured.leave_distance, k.enter[0], k.measured.enter_distance);
  EXPECT_LE(r.position, 0.02);
  EXPECT_LE(r.heading, 4.0);
}

// The strikes of the motions that are neither cycles nor the walk-jog above, found as gv-graph finds
// them in a clip without a cycle (headings over a second), and their root motion. Measured: 8 of 8
// within a frame; 2 extra, both in the kick, as its kicking foot comes down past the standing one; root
// within 0.39, 0.29 and 0.52 cm and heading within 0.86°, 2.78° and 0.62° in idle-walk, walk-idle and
// jog-walk (the kick's heading is IdleAndKick's).
TEST(Graph, StrikesOfTheOtherMotions) {
  StrikeScore total;
  for (std::string n : {"idle-walk", "walk-idle", "jog-walk", "kick"}) {
    const synth::Motion& m = filmed(n);
    ClipSamples clip = read_clip_samples((scratch() / (n + ".avi")).string(), FloorFrame{});
    const double height = body_height(clip);
    std::vector<RootPose> root = root_motion(clip, {25});
    StrikeScore s = score(heel_strikes(foot_tracks(clip, root, height), -1, height), m.heel_strikes);
    RootScore r = score(root, m);
    std::printf("%s: strikes %d of %d within a frame, %d extra; root within %.2f cm, heading within %.2f°\n",
                n.c_str(), s.matched, s.truth, s.extra, 100 * r.position, r.heading);
    EXPECT_LE(r.position, 0.02) << n;
    if (n != "kick") {
      EXPECT_LE(r.heading, 3.0) << n;
    }
    total.matched += s.matched, total.truth += s.truth, total.extra += s.extra;
  }
  EXPECT_GE(total.matched, 0.95 * total.truth);
  EXPECT_LE(total.extra, 2);
}

// Bad input: one line naming the clip.
TEST(Graph, RefusesBadClips) {
  filmed("walk", 5, "walk-short");
  try {
    graph_of({"walk-short"});
    FAIL() << "a 5-frame walk made a cycle";
  } catch (const Error& e) {
    EXPECT_NE(e.reason().find("5 frames, too short for a cycle (at least 10"), std::string::npos) << e.reason();
  }
  // Idle and jog have nothing alike: the transition between them cannot join.
  filmed("idle");
  filmed("jog");
  filmed("walk-jog");
  fs::copy_file(scratch() / "walk-jog.avi", scratch() / "idle-jog.avi", fs::copy_options::overwrite_existing);
  GraphOptions o;
  o.inputs = {(scratch() / "idle.avi").string(), (scratch() / "jog.avi").string(), (scratch() / "idle-jog.avi").string()};
  o.output = (scratch() / "graph.json").string();
  o.max_distance = 0.1;
  try {
    build_motion_graph(o);
    FAIL() << "a walk-jog joined idle";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), o.inputs[2]);
    EXPECT_NE(e.reason().find("no frame of " + o.inputs[0] + " is alike enough"), std::string::npos) << e.reason();
  }
}

} // namespace
} // namespace gv::graph
