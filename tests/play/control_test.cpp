// gv-play's control without OpenGL: where a graph starts, that clips are left only at allowed frames,
// the route through transitions, root motion continuing across switches, turns, and the script parser.
#include "tools/gv-play/content.h"
#include "tools/gv-play/control.h"
#include "tools/gv-play/view.h"

#include "libshared/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

gv::MotionClip clip(const std::string& name, int frames, double speed, bool cyclic) {
  gv::MotionClip c;
  c.name = name;
  c.video = name + ".avi";
  c.frames = frames;
  c.cyclic = cyclic;
  for (int f = 0; f < frames; ++f) {
    gv::RootPose r;
    r.position = Eigen::Vector3d(speed * f, 0, 1);
    c.root.push_back(r);
  }
  return c;
}

gv::MotionClip transition(const std::string& from, const std::string& to, int frames, std::vector<int> leave,
                          std::vector<int> enter) {
  gv::MotionClip t = clip(from + "-" + to, frames, 0.05, false);
  t.from = from;
  t.to = to;
  t.leave = std::move(leave);
  t.enter = std::move(enter);
  return t;
}

// A kick that is not cyclic first, then idle, walk and jog in a line: idle ↔ walk ↔ jog.
gv::MotionGraph line_graph() {
  gv::MotionGraph g;
  g.clips = {clip("kick", 6, 0, false), clip("idle", 10, 0, true), clip("walk", 10, 0.1, true),
             clip("jog", 8, 0.2, true)};
  g.clips[1].leave = {0, 5};
  g.clips[2].leave = {3};
  g.clips[3].leave = {0};
  g.transitions = {transition("idle", "walk", 4, {5}, {2}), transition("walk", "idle", 4, {3}, {0}),
                   transition("walk", "jog", 3, {3}, {0}), transition("jog", "walk", 3, {0}, {3})};
  return g;
}

TEST(GraphPlayback, StartsInTheFirstCyclicClip) {
  gv::MotionGraph g = line_graph();
  gv::GraphPlayback p(g);
  EXPECT_EQ(p.current().name, "idle");
  EXPECT_EQ(p.frame(), 0);
}

TEST(GraphPlayback, CyclesUntilAskedAndLeavesOnlyAtAllowedFrames) {
  gv::MotionGraph g = line_graph();
  gv::GraphPlayback p(g);
  for (int i = 0; i < 23; ++i) p.step();
  EXPECT_EQ(p.current().name, "idle");
  EXPECT_EQ(p.frame(), 3);
  ASSERT_TRUE(p.request("walk"));
  p.step(); // frame 4 is not a leave frame of idle→walk
  EXPECT_EQ(p.current().name, "idle");
  EXPECT_EQ(p.frame(), 4);
  p.step(); // frame 5 is shown, then
  EXPECT_EQ(p.frame(), 5);
  p.step(); // the transition begins
  EXPECT_EQ(p.current().name, "idle-walk");
  EXPECT_EQ(p.frame(), 0);
  for (int i = 0; i < 3; ++i) p.step();
  EXPECT_EQ(p.frame(), 3);
  p.step(); // and arrives at walk's enter frame
  EXPECT_EQ(p.current().name, "walk");
  EXPECT_EQ(p.frame(), 2);
}

TEST(GraphPlayback, RoutesThroughIntermediateClips) {
  gv::MotionGraph g = line_graph();
  gv::GraphPlayback p(g);
  ASSERT_TRUE(p.request("jog"));
  std::vector<std::string> seen;
  for (int i = 0; i < 60 && p.current().name != "jog"; ++i) {
    if (seen.empty() || seen.back() != p.current().name) seen.push_back(p.current().name);
    p.step();
  }
  seen.push_back(p.current().name);
  EXPECT_EQ(seen, (std::vector<std::string>{"idle", "idle-walk", "walk", "walk-jog", "jog"}));
}

TEST(GraphPlayback, EveryClipIsLeftAtAFrameItsTransitionAllows) {
  gv::MotionGraph g = line_graph();
  gv::GraphPlayback p(g);
  const char* asks[] = {"jog", "idle", "walk", "idle", "jog", "walk"};
  for (int round = 0; round < 6; ++round) {
    ASSERT_TRUE(p.request(asks[round]));
    for (int i = 0; i < 40; ++i) {
      std::string before = p.current().name;
      int frame = p.frame();
      bool was_clip = p.segment() < static_cast<int>(g.clips.size());
      p.step();
      if (was_clip && p.current().name != before) {
        EXPECT_EQ(p.frame(), 0);
        EXPECT_EQ(p.current().from, before);
        EXPECT_NE(std::find(p.current().leave.begin(), p.current().leave.end(), frame), p.current().leave.end())
            << before << " left at frame " << frame;
      }
    }
  }
}

TEST(GraphPlayback, UnknownOrUnreachableRequestsChangeNothing) {
  gv::MotionGraph g = line_graph();
  gv::GraphPlayback p(g);
  EXPECT_FALSE(p.request("dance"));
  EXPECT_FALSE(p.request("kick")); // no transition reaches it
  EXPECT_EQ(p.target(), "idle");
}

TEST(GraphPlayback, RootMotionContinuesAcrossLoopsAndSwitches) {
  gv::MotionGraph g = line_graph();
  gv::GraphPlayback p(g);
  ASSERT_TRUE(p.request("walk"));
  for (int i = 0; i < 12; ++i) p.step();
  ASSERT_EQ(p.current().name, "walk");
  // From here on walk steps 0.1 m per frame, also over its wrap from frame 9 to 0.
  double x = p.root().position.x();
  for (int i = 0; i < 15; ++i) {
    p.step();
    EXPECT_NEAR(p.root().position.x() - x, 0.1, 1e-12) << "at walk frame " << p.frame();
    x = p.root().position.x();
  }
}

TEST(GraphPlayback, TurnsRotateTheWalkAboutTheRoot) {
  gv::MotionGraph g = line_graph();
  g.clips[1].leave = {0};
  gv::GraphPlayback p(g);
  ASSERT_TRUE(p.request("walk"));
  while (p.current().name != "walk") p.step();
  Eigen::Vector3d before = p.root().position;
  p.turn(std::numbers::pi / 2);
  EXPECT_NEAR((p.root().position - before).norm(), 0, 1e-12);
  EXPECT_NEAR(p.root().heading, std::numbers::pi / 2, 1e-12);
  p.step();
  EXPECT_NEAR(p.root().position.x() - before.x(), 0, 1e-12);
  EXPECT_NEAR(p.root().position.y() - before.y(), 0.1, 1e-12);
}

TEST(Script, ParsesClipsAndTurns) {
  gv::MotionGraph g = line_graph();
  auto events = gv::parse_script("0:idle 50:walk 80:turn=-30 120:jog", g);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[1].frame, 50);
  EXPECT_EQ(events[1].clip, "walk");
  EXPECT_TRUE(events[2].clip.empty());
  EXPECT_DOUBLE_EQ(events[2].turn_degrees, -30);
}

TEST(Script, RefusesBadEntries) {
  gv::MotionGraph g = line_graph();
  for (const char* bad : {"idle", "x:idle", "-1:idle", "5:dance", "5:turn=left", "10:walk 5:idle", ":walk"})
    EXPECT_THROW(gv::parse_script(bad, g), gv::UsageError) << bad;
}

TEST(CameraView, ProjectsLikeTheCamera) {
  gv::Camera c;
  c.width = 640;
  c.height = 480;
  c.K << 700, 0.5, 318.2, 0, 710, 241.7, 0, 0, 1;
  c.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  c.t = Eigen::Vector3d(0.1, -0.2, 4);
  gv::ViewMatrices v = gv::camera_view(c, 0.1, 100);
  for (const Eigen::Vector3d& X : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, -0.3, 0.2), Eigen::Vector3d(-1, 1, 1)}) {
    Eigen::Vector4d clip = v.projection * v.view * X.homogeneous();
    Eigen::Vector2d ndc = clip.head<2>() / clip.w();
    Eigen::Vector2d pixel((ndc.x() + 1) * c.width / 2 - 0.5, (1 - ndc.y()) * c.height / 2 - 0.5);
    EXPECT_NEAR((pixel - c.project(X)).norm(), 0, 1e-9);
    EXPECT_GT(clip.w(), 0);
    EXPECT_LT(std::abs(clip.z() / clip.w()), 1);
  }
}

TEST(WorldFromRig, PutsUpOnZAndTheFloorAtZero) {
  Eigen::Isometry3d w = gv::world_from_rig(Eigen::Vector3d(0, 1, 0), 0.5);
  EXPECT_NEAR((w.linear() * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR(w.linear().determinant(), 1, 1e-12);
  for (const Eigen::Vector3d& on_floor : {Eigen::Vector3d(1, 0.5, 2), Eigen::Vector3d(-3, 0.5, 0.1)})
    EXPECT_NEAR((w * on_floor).z(), 0, 1e-12);
  EXPECT_NEAR((w * Eigen::Vector3d(0, 2.5, 0)).z(), 2, 1e-12);
  EXPECT_TRUE(gv::world_from_rig(Eigen::Vector3d::UnitZ(), 0).isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_NEAR((gv::world_from_rig(-Eigen::Vector3d::UnitZ(), 0).linear() * -Eigen::Vector3d::UnitZ()).z(), 1, 1e-12);
}

// The vertex shader's decoding of pack_normal (renderer.cpp), written out here as the format's check.
Eigen::Vector3f unpack_normal(std::uint16_t code) {
  Eigen::Vector2f e(static_cast<float>(code & 255) / 127.5f - 1, static_cast<float>(code >> 8) / 127.5f - 1);
  Eigen::Vector3f n(e.x(), e.y(), 1 - std::abs(e.x()) - std::abs(e.y()));
  float fold = std::max(-n.z(), 0.0f);
  n.x() += n.x() >= 0 ? -fold : fold;
  n.y() += n.y() >= 0 ? -fold : fold;
  return n.normalized();
}

TEST(PackNormal, RoundTripsWithinAFewDegreesEverywhere) {
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    // A spiral over the whole sphere, both poles and the folded lower half included.
    double z = 1 - 2 * (i + 0.5) / 2000, phi = i * 2.399963;
    Eigen::Vector3f n(static_cast<float>(std::sqrt(1 - z * z) * std::cos(phi)),
                      static_cast<float>(std::sqrt(1 - z * z) * std::sin(phi)), static_cast<float>(z));
    worst = std::max(worst, static_cast<double>(std::acos(std::clamp(unpack_normal(gv::pack_normal(n)).dot(n), -1.0f, 1.0f))));
  }
  EXPECT_LT(worst * 180 / std::numbers::pi, 1.0);
  for (const Eigen::Vector3f& axis : {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(1, 0, 0)})
    EXPECT_LT((unpack_normal(gv::pack_normal(axis)) - axis).norm(), 0.02) << axis.transpose();
}

} // namespace
