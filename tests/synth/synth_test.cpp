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
#include <map>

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

namespace {

// The posed skin's vertices, less the pelvis: the body's own shape and motion, wherever it has travelled.
std::vector<Eigen::Vector3d> body(const Actor& a, const Pose& p) {
  gv::Mesh m = pose_mesh(a, p);
  std::vector<Eigen::Vector3d> v;
  for (auto h : m.vertices()) {
    auto q = m.point(h);
    v.push_back(Eigen::Vector3d(q[0], q[1], q[2]) - p.root);
  }
  return v;
}

double farthest(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

double rms(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]).squaredNorm();
  return std::sqrt(s / double(a.size()));
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The worst frame-to-frame change of the skin (all of it, root travel too: a jump of the root between
// cycles is a jump) over the median of the 8 changes around it.
double worst_change(const Actor& a, const std::vector<Pose>& poses) {
  std::vector<std::vector<Eigen::Vector3d>> skins;
  for (const auto& p : poses) {
    gv::Mesh m = pose_mesh(a, p);
    skins.emplace_back();
    for (auto h : m.vertices()) skins.back().push_back(Eigen::Vector3d(m.point(h)[0], m.point(h)[1], m.point(h)[2]));
  }
  std::vector<double> change;
  for (std::size_t f = 0; f + 1 < skins.size(); ++f) change.push_back(rms(skins[f + 1], skins[f]));
  double worst = 0;
  for (std::size_t f = 4; f + 4 < change.size(); ++f) {
    std::vector<double> around;
    for (std::size_t g = f - 4; g <= f + 4; ++g)
      if (g != f) around.push_back(change[g]);
    worst = std::max(worst, change[f] / median(around));
  }
  return worst;
}

} // namespace

// A varied walk and jog: three cycles, each cycle (strike to strike of one heel) a frame or two
// longer or shorter than the one before, never the same pose a cycle on yet never far from it, smooth
// all through (a control with one jump between cycles shows what a jump measures), and the heel on the
// floor at every true strike. Measured (seed 1), a cycle on being the frame one strike-to-strike cycle
// of the left heel on, or the nearer of the frames either side of it: walk, cycle 26, 78 frames, cycles
// 25 27 (left) and 25 27 (right), a cycle on the farthest vertex 12.6–113.5 mm away and the skin 32.7
// mm rms at most (most of it a fraction of a frame's swing: the cycles are no whole number of frames);
// jog, cycle 17, 51 frames, cycles 18 16 and 16 18, 30.3–66.7 mm, 23.4 mm rms; the worst frame-to-frame
// change 1.25× and 1.15× the median of the 8 around it.
TEST(Synth, VariedCyclesDifferEachTimeAndStaySmooth) {
  for (const char* name : {"walk", "jog"}) {
    Motion m = make_motion(actor(), name, 1, 0, Performance::varied);
    const int n = int(m.poses.size());
    EXPECT_EQ(n, 3 * m.cycle) << name;
    // Successive cycles from the true strikes.
    bool differ = false;
    std::string lengths;
    for (int side = 0; side < 2; ++side) {
      const auto& s = m.heel_strikes[std::size_t(side)];
      ASSERT_GE(s.size(), 2u) << name;
      for (std::size_t k = 1; k < s.size(); ++k) {
        int length = s[k] - s[k - 1];
        lengths += ' ';
        lengths += std::to_string(length);
        EXPECT_LE(std::abs(length - m.cycle), 2) << name;
        if (k >= 2) {
          int before = s[k - 1] - s[k - 2];
          EXPECT_LE(std::abs(length - before), 2) << name;
          differ |= length != before;
        }
      }
      lengths += side == 0 ? " |" : "";
    }
    EXPECT_TRUE(differ) << name << ": cycles" << lengths;
    // A cycle on (the left heel's next strike), the nearest frame within one is never the same pose,
    // nor far from it: its farthest vertex is more than a millimetre away, the skin within a few cm.
    const auto& s = m.heel_strikes[0];
    double apart = 1e9, off = 0, off_farthest = 0;
    for (int f = s[0]; f < s[1]; f += 2) {
      auto here = body(actor(), m.poses[std::size_t(f)]);
      double best_rms = 1e9, best_farthest = 1e9;
      for (int g = f + s[1] - s[0] - 1; g <= f + s[1] - s[0] + 1; ++g) {
        if (g >= n) continue;
        auto there = body(actor(), m.poses[std::size_t(g)]);
        best_rms = std::min(best_rms, rms(here, there));
        best_farthest = std::min(best_farthest, farthest(here, there));
      }
      apart = std::min(apart, best_farthest);
      off = std::max(off, best_rms);
      off_farthest = std::max(off_farthest, best_farthest);
    }
    double smooth = worst_change(actor(), m.poses);
    std::printf("%s: cycle %d, %d frames, cycles%s; a cycle on: farthest vertex %.1f..%.1f mm, rms up to %.1f mm; "
                "worst change %.2f × the median around it\n", name, m.cycle, n, lengths.c_str(), 1000 * apart,
                1000 * off_farthest, 1000 * off, smooth);
    EXPECT_GT(apart, 0.001) << name;
    EXPECT_LT(off, 0.04) << name;
    EXPECT_LT(smooth, 1.5) << name;
    // The control: the same clip cut from its first cycle's strike back to a frame half a cycle on.
    std::vector<Pose> cut(m.poses.begin(), m.poses.begin() + s[1]);
    cut.insert(cut.end(), m.poses.begin() + s[0] + m.cycle / 2, m.poses.end());
    EXPECT_GT(worst_change(actor(), cut), 1.5) << name;
    // Every true strike has the heel on the floor.
    for (int side = 0; side < 2; ++side)
      for (int f : m.heel_strikes[std::size_t(side)])
        EXPECT_LT(heel(actor(), m.poses[std::size_t(f)], side).z(), 0.004) << name << " frame " << f;
  }
}

// Every varied motion too is one closed genus-0 surface a frame, limbs clear of the body, feet on the
// floor, and each of its true strikes has the heel on the floor: within 3 mm in the gaits (the test
// above), within 7 mm as the kicking foot comes down flat on the idle's stance (measured 6.2 mm).
TEST(Synth, VariedMotionsStayGenusZeroWithHeelsDownAtStrikes) {
  for (const auto& name : motion_names()) {
    Motion m = make_motion(actor(), name, 1, 0, Performance::varied);
    for (std::size_t f = 0; f < m.poses.size(); f += 5) {
      gv::Mesh posed = pose_mesh(actor(), m.poses[f]);
      EXPECT_TRUE(gv::mesh_topology(posed).sphere_like()) << name << " frame " << f;
      EXPECT_GT(limb_clearance(actor(), posed), 0.03) << name << " frame " << f;
      double lowest = 1e9;
      for (auto v : posed.vertices()) lowest = std::min(lowest, posed.point(v)[2]);
      EXPECT_LT(std::abs(lowest), name.find("jog") != std::string::npos ? 0.04 : 0.01) << name << " frame " << f;
    }
    for (int side = 0; side < 2; ++side)
      for (int f : m.heel_strikes[std::size_t(side)])
        EXPECT_LT(heel(actor(), m.poses[std::size_t(f)], side).z(), 0.007) << name << " frame " << f;
  }
}

// A varied take's feet stay put while they are down: in the walk and the jog, no heel or toe moves
// more than 5 cm along the floor while it is within 3 mm of it. Measured: 3.9 cm (walk) and 2.8 cm
// (jog), the toes as they leave the floor; the exact walk's, which lands on the ball of the foot, 35 cm.
TEST(Synth, VariedFeetStayPut) {
  for (const char* name : {"walk", "jog"}) {
    Motion m = make_motion(actor(), name, 1, 0, Performance::varied);
    double worst = 0;
    for (int side = 0; side < 2; ++side) {
      const int foot = side == 0 ? kFootL : kFootR;
      const Bone& b = actor().bones[std::size_t(foot)];
      for (const Eigen::Vector3d& point : {Eigen::Vector3d(b.head.x() - 0.07 * actor().height / 1.75, b.head.y(), 0),
                                           Eigen::Vector3d(b.tail.x(), b.tail.y(), 0)}) {
        double lo = 0, hi = 0;
        bool down = false;
        for (const Pose& pose : m.poses) {
          Eigen::Vector3d p = bone_transforms(actor(), pose)[std::size_t(foot)] * point;
          if (p.z() < 0.003) {
            if (!down) lo = hi = p.x();
            lo = std::min(lo, p.x()), hi = std::max(hi, p.x()), down = true;
          } else {
            if (down) worst = std::max(worst, hi - lo);
            down = false;
          }
        }
      }
    }
    std::printf("%s: a foot that is down slides %.1f cm at most\n", name, 100 * worst);
    EXPECT_LT(worst, 0.05) << name;
  }
}

// A varied transition or kick begins off the pose of the clip it leaves: its first frame is no frame of
// that clip's, exact or varied, while an exact one begins on the exact clip's first frame. Measured (the
// farthest vertex, at the nearest frame): exact 0.0 mm for all five; varied, from the varied clip,
// idle-walk 16.6, walk-idle 14.9, walk-jog 22.3, jog-walk 44.1, kick 18.9 mm (from the exact clip, whose
// gait's legs differ, 22.6, 241.5, 204.4, 103.9, 25.2 mm).
TEST(Synth, VariedTransitionsBeginOffTheCycle) {
  const std::vector<std::pair<std::string, std::string>> leaves = {
      {"idle-walk", "idle"}, {"walk-idle", "walk"}, {"walk-jog", "walk"}, {"jog-walk", "jog"}, {"kick", "idle"}};
  std::map<std::pair<std::string, Performance>, std::vector<std::vector<Eigen::Vector3d>>> clips;
  auto clip = [&](const std::string& name, Performance p) -> const std::vector<std::vector<Eigen::Vector3d>>& {
    auto& c = clips[{name, p}];
    if (c.empty())
      for (const Pose& pose : make_motion(actor(), name, 1, 0, p).poses) c.push_back(body(actor(), pose));
    return c;
  };
  for (const auto& [name, from] : leaves) {
    auto nearest = [&](Performance p, Performance of) {
      auto first = body(actor(), make_motion(actor(), name, 1, 1, p).poses[0]);
      double best = 1e9;
      for (const auto& frame : clip(from, of)) best = std::min(best, farthest(first, frame));
      return best;
    };
    double on = nearest(Performance::exact, Performance::exact),
           off_exact = nearest(Performance::varied, Performance::exact),
           off_varied = nearest(Performance::varied, Performance::varied);
    std::printf("%s from %s: exact %.1f mm, varied %.1f mm from the exact clip, %.1f mm from the varied one\n",
                name.c_str(), from.c_str(), 1000 * on, 1000 * off_exact, 1000 * off_varied);
    EXPECT_LT(on, 1e-4) << name;
    EXPECT_GT(std::min(off_exact, off_varied), 0.01) << name;
  }
}

// The same seed gives the same varied take to the bit; another seed another take.
TEST(Synth, VariedTakesRepeat) {
  Motion a = make_motion(actor(), "walk-jog", 1, 0, Performance::varied);
  Motion b = make_motion(actor(), "walk-jog", 1, 0, Performance::varied);
  Motion c = make_motion(actor(), "walk-jog", 2, 0, Performance::varied);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t f = 0; f < a.poses.size(); ++f) {
    EXPECT_EQ(a.poses[f].root, b.poses[f].root);
    EXPECT_EQ(a.poses[f].hem, b.poses[f].hem);
    for (int bone = 0; bone < kBoneCount; ++bone) EXPECT_EQ(a.poses[f].rotation[bone], b.poses[f].rotation[bone]);
  }
  EXPECT_EQ(a.heel_strikes, b.heel_strikes);
  EXPECT_NE(a.poses[5].root, c.poses[5].root);
}
