#include "formats/motion_graph.h"
#include "tests/scratch_dir.h"

#include "libshared/error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

gv::MotionClip clip(const std::string& name, int frames, bool cyclic) {
  gv::MotionClip c;
  c.name = name;
  c.video = name + ".avi";
  c.frames = frames;
  c.cyclic = cyclic;
  for (int f = 0; f < frames; ++f) c.root.push_back({Eigen::Vector3d(0.05 * f, 0, 0.9), 0.01 * f});
  c.leave = {0, frames / 2};
  c.enter = {0};
  return c;
}

gv::MotionGraph small_graph() {
  gv::MotionGraph g;
  g.clips = {clip("idle", 10, true), clip("walk", 25, true)};
  gv::MotionClip t = clip("idle-walk", 5, false);
  t.from = "idle";
  t.to = "walk";
  t.leave = {5};
  t.enter = {0};
  g.transitions = {t};
  return g;
}

fs::path scratch(const std::string& name) {
  static const fs::path dir = gv::test::scratch_dir("motion-graph-test");
  return dir / name;
}

std::string error_of(const std::string& text) {
  auto path = scratch("bad.json");
  std::ofstream(path) << text;
  try {
    gv::read_motion_graph(path.string());
  } catch (const gv::Error& e) {
    return e.reason();
  }
  return "no error";
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

} // namespace

TEST(MotionGraph, RoundTrip) {
  auto path = scratch("graph.json");
  gv::write_motion_graph(small_graph(), path.string());
  gv::MotionGraph g = gv::read_motion_graph(path.string());
  ASSERT_EQ(g.clips.size(), 2u);
  ASSERT_EQ(g.transitions.size(), 1u);
  EXPECT_EQ(g.clips[1].name, "walk");
  EXPECT_TRUE(g.clips[1].cyclic);
  EXPECT_EQ(g.clips[1].root[24].position.x(), 0.05 * 24);
  EXPECT_EQ(g.clips[1].root[24].heading, 0.01 * 24);
  EXPECT_EQ(g.transitions[0].from, "idle");
  EXPECT_EQ(g.transitions[0].leave, std::vector<int>{5});
  // Byte-stable: writing what was read gives the same file.
  auto again = scratch("again.json");
  gv::write_motion_graph(g, again.string());
  EXPECT_EQ(slurp(path), slurp(again));
}

// What gv-graph measured travels with the graph and comes back as written, byte for byte.
TEST(MotionGraph, MeasuresRoundTrip) {
  gv::MotionGraph g = small_graph();
  gv::MotionMeasures& m = g.clips[1].measured;
  m.present = m.has_strikes = true;
  m.heel_strikes[0] = {3, 16};
  m.heel_strikes[1] = {9};
  m.cycle_start = 1;
  m.cycle_end = 24;
  m.cycle_distance = 0.004;
  m.step_distance = 0.03;
  gv::MotionMeasures& t = g.transitions[0].measured;
  t.present = true;
  t.leave_distance = 0.02;
  t.enter_distance = 0.05;
  auto path = scratch("measured.json");
  gv::write_motion_graph(g, path.string());
  gv::MotionGraph read = gv::read_motion_graph(path.string());
  EXPECT_FALSE(read.clips[0].measured.present);
  EXPECT_EQ(read.clips[1].measured.heel_strikes[0], (std::vector<int>{3, 16}));
  EXPECT_EQ(read.clips[1].measured.heel_strikes[1], std::vector<int>{9});
  EXPECT_EQ(read.clips[1].measured.cycle_start, 1);
  EXPECT_EQ(read.clips[1].measured.cycle_end, 24);
  EXPECT_EQ(read.clips[1].measured.cycle_distance, 0.004);
  EXPECT_FALSE(read.transitions[0].measured.has_strikes);
  EXPECT_EQ(read.transitions[0].measured.enter_distance, 0.05);
  EXPECT_EQ(read.transitions[0].measured.cycle_start, -1);
  auto again = scratch("measured-again.json");
  gv::write_motion_graph(read, again.string());
  EXPECT_EQ(slurp(path), slurp(again));
  EXPECT_NE(slurp(path).find(R"("cycle": [)"), std::string::npos);
}

TEST(MotionGraph, SchemaErrorsNameTheField) {
  const std::string head = R"({"format": "gv-motion-graph", "version": 1, "fps": 25, )";
  const std::string idle =
      R"({"name": "idle", "video": "i.avi", "frames": 2, "cyclic": true, "root": [[0,0,0,0],[0,0,0,0]], "leave": [0], "enter": [0]})";
  EXPECT_EQ(error_of(""), "empty file");
  EXPECT_EQ(error_of("{not json"), "not JSON");
  EXPECT_EQ(error_of(R"({"format": "other"})"), "format: expected \"gv-motion-graph\"");
  EXPECT_EQ(error_of(head + R"("transitions": []})"), "clips: missing");
  EXPECT_EQ(error_of(head + R"("clips": [], "transitions": []})"), "clips: expected a non-empty array");
  EXPECT_EQ(error_of(head + R"("clips": [{"name": "idle"}], "transitions": []})"), "clips[0].video: missing");
  EXPECT_EQ(error_of(head + R"("clips": [{"name": "idle", "video": "i.avi", "frames": 3, "cyclic": true, "root": [[0,0,0,0]], "leave": [], "enter": []}], "transitions": []})"),
            "clips[0].root: 1 poses for 3 frames");
  EXPECT_EQ(error_of(head + R"("clips": [{"name": "idle", "video": "i.avi", "frames": 1, "cyclic": true, "root": [[0,0,"x",0]], "leave": [], "enter": []}], "transitions": []})"),
            "clips[0].root[0]: expected finite numbers");
  EXPECT_EQ(error_of(head + R"("clips": [{"name": "idle", "video": "i.avi", "frames": 1, "cyclic": true, "root": [[0,0,0,0]], "leave": [4], "enter": []}], "transitions": []})"),
            "clips[0].leave[0]: frame 4 outside 0..0");
  EXPECT_EQ(error_of(head + R"("clips": [)" + idle + "," + idle + R"(], "transitions": []})"),
            "clips[1].name: 'idle' is used twice");
  EXPECT_EQ(error_of(head + R"("clips": [)" + idle +
                     R"(], "transitions": [{"name": "t", "video": "t.avi", "frames": 1, "root": [[0,0,0,0]], "from": "idle", "to": "jog", "leave": [0], "enter": [0]}]})"),
            "transitions[0].to: no clip named 'jog'");
  EXPECT_EQ(error_of(head + R"("fps": -1})"), "fps: must be positive");
  const std::string measured =
      R"({"name": "idle", "video": "i.avi", "frames": 2, "cyclic": true, "root": [[0,0,0,0],[0,0,0,0]], "leave": [0], "enter": [0], "measured": )";
  EXPECT_EQ(error_of(head + R"("clips": [)" + measured + R"({"cycle": [1, 0]}}], "transitions": []})"),
            "clips[0].measured.cycle: expected [start, end], start ≤ end");
  EXPECT_EQ(error_of(head + R"("clips": [)" + measured + R"({"heel_strikes": {"left": [2], "right": []}}}], "transitions": []})"),
            "clips[0].measured.heel_strikes.left[0]: frame 2 outside 0..1");
  EXPECT_EQ(error_of(head + R"("clips": [)" + measured + R"({"cycle_distance": -1}}], "transitions": []})"),
            "clips[0].measured.cycle_distance: must not be negative");
}

TEST(MotionGraph, MissingFile) {
  EXPECT_THROW(gv::read_motion_graph("/nonexistent/graph.json"), gv::Error);
}
