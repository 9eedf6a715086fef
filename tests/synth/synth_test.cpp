// gv-synth's actor and motions: every frame's skin is one closed genus-0 surface with the limbs clear of
// the body, cyclic motions close exactly, seeds differ and repeat, and the renderer's mask agrees with
// its image.
#include "libshared/mesh_topology.h"
#include "tools/gv-synth/actor.h"
#include "tools/gv-synth/motion.h"
#include "tools/gv-synth/pose.h"
#include "tools/gv-synth/render.h"
#include "tools/gv-synth/studio.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace gv::synth;

namespace {

const Actor& actor() {
  static const Actor a = make_actor(1, 0.02);
  return a;
}

// Smallest distance between the vertices of the forearms and hands and those of the torso and legs.
double limb_clearance(const Actor& a, const gv::Mesh& m) {
  std::vector<Eigen::Vector3d> limb, body;
  for (auto v : m.vertices()) {
    int b = a.dominant_bone[std::size_t(v.idx())];
    auto p = m.point(v);
    Eigen::Vector3d x(p[0], p[1], p[2]);
    if (b == kForearmL || b == kHandL || b == kForearmR || b == kHandR) limb.push_back(x);
    if (b <= kChest || (b >= kThighL && b <= kFootR)) body.push_back(x);
  }
  double best = 1e9;
  for (const auto& p : limb)
    for (const auto& q : body) best = std::min(best, (p - q).squaredNorm());
  return std::sqrt(best);
}

} // namespace

TEST(Synth, RestSkinIsASphere) {
  auto t = gv::mesh_topology(actor().rest);
  EXPECT_TRUE(t.sphere_like()) << "components " << t.components << " genus " << t.genus;
}

TEST(Synth, EveryMotionStaysGenusZeroWithLimbsClear) {
  for (const auto& name : motion_names()) {
    Motion m = make_motion(actor(), name, 1);
    ASSERT_EQ(int(m.poses.size()), m.natural_frames);
    for (std::size_t f = 0; f < m.poses.size(); f += 4) {
      gv::Mesh posed = pose_mesh(actor(), m.poses[f]);
      auto t = gv::mesh_topology(posed);
      EXPECT_TRUE(t.sphere_like()) << name << " frame " << f;
      EXPECT_GT(limb_clearance(actor(), posed), 0.03) << name << " frame " << f;
      double lowest = 1e9;
      for (auto v : posed.vertices()) lowest = std::min(lowest, posed.point(v)[2]);
      EXPECT_LT(std::abs(lowest), std::string(name).find("jog") != std::string::npos ? 0.04 : 0.01) << name << " frame " << f;
    }
  }
}

TEST(Synth, CyclicMotionsCloseExactly) {
  for (const char* name : {"idle", "walk", "jog"}) {
    Motion m = make_motion(actor(), name, 1);
    Motion longer = make_motion(actor(), name, 1, m.cycle + 1);
    gv::Mesh first = pose_mesh(actor(), m.poses.front());
    gv::Mesh after = pose_mesh(actor(), longer.poses.back());
    double worst = 0;
    for (auto v : first.vertices()) {
      auto d = after.point(v) - first.point(v) - gv::Mesh::Point(m.cycle_displacement.x(), 0, 0);
      worst = std::max(worst, d.norm());
    }
    EXPECT_LT(worst, 1e-6) << name;
  }
}

TEST(Synth, WalkHasHeelStrikesOnBothFeet) {
  Motion m = make_motion(actor(), "walk", 1);
  EXPECT_EQ(m.heel_strikes[0].size(), 1u);
  EXPECT_EQ(m.heel_strikes[1].size(), 1u);
  EXPECT_GT(m.cycle_displacement.x(), 1.0);
}

TEST(Synth, SeedsDifferAndRepeat) {
  Actor a = make_actor(2, 0.02), b = make_actor(2, 0.02), c = make_actor(3, 0.02);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.rest.n_vertices(), b.rest.n_vertices());
  EXPECT_NE(a.height, c.height);
  EXPECT_NE(make_motion(a, "walk", 2).cycle * 1000 + a.style.stripe_period,
            make_motion(c, "walk", 3).cycle * 1000 + c.style.stripe_period);
}

TEST(Synth, MaskMatchesImage) {
  gv::Rig rig = studio_rig(3, 96, 72);
  Motion m = make_motion(actor(), "idle", 1, 1);
  gv::Mesh posed = pose_mesh(actor(), m.poses[0]);
  View v = render_view(rig.cameras[0], make_backdrop(rig.cameras[0]), actor(), posed, {}, 1);
  int person = cv::countNonZero(v.mask);
  EXPECT_GT(person, 50);
  EXPECT_LT(person, 96 * 72 / 4);
  // Inside the mask the image is not blue.
  int blue = 0;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x)
      if (v.mask.at<unsigned char>(y, x)) {
        auto p = v.image.at<cv::Vec3b>(y, x);
        blue += p[0] > 2 * std::max(p[1], p[2]);
      }
  EXPECT_LT(blue, person / 10);
}
