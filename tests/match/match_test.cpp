// gv-match's properties on gv-synth's actor, where material coordinates give every pixel's true
// counterpart: a self-match stays put, a copy whose sphere map is turned is found, no triangle is ever
// inverted, the seams hold, the bytes do not depend on the thread count, a subject turned round is found
// by the yaw search, and bad inputs are refused. 65² images keep the test to seconds; scripts/bench-match
// measures the full 257² figures.
#include "formats/geometry_image.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"
#include "tests/remesh/synth_frame.h"
#include "libshared/geometry_image_match.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace gv::match {
namespace {

namespace fs = std::filesystem;

// The image of one frame of a motion, its sphere map turned by `turn` first.
GeometryImage frame_image(const synth::Actor& actor, const std::string& motion, int frame, int size,
                          const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  synth::Motion m = synth::make_motion(actor, motion, 1, frame + 1);
  Mesh posed = synth::pose_mesh(actor, m.poses[static_cast<std::size_t>(frame)]);
  return remesh::testing::posed_image(std::move(posed), motion, size, turn);
}

struct Error {
  double mean = 0, p95 = 0;
};

Error material_error(const GeometryImage& matched, const GeometryImage& target) {
  const auto a = vector_channels(matched, "M"), b = vector_channels(target, "M");
  EXPECT_EQ(a.size(), b.size());
  std::vector<double> e;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) e.push_back((a[i] - b[i]).cast<double>().norm());
  std::sort(e.begin(), e.end());
  double sum = 0;
  for (double x : e) sum += x;
  return {sum / double(e.size()), e[static_cast<std::size_t>(0.95 * double(e.size() - 1))]};
}

class Match : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    actor = new synth::Actor(synth::make_actor(1, 0.02));
    walk0 = new GeometryImage(frame_image(*actor, "walk", 0, 65));
    walk1 = new GeometryImage(frame_image(*actor, "walk", 1, 65));
  }
  static void TearDownTestSuite() {
    delete actor;
    delete walk0;
    delete walk1;
  }
  static GeometryImage run(const GeometryImage& source, const GeometryImage& target, MatchReport& report,
                           const MatchOptions& options = {}) {
    return match_images({source, "source"}, {target, "target"}, options, report);
  }
  static synth::Actor* actor;
  static GeometryImage *walk0, *walk1;
};
synth::Actor* Match::actor = nullptr;
GeometryImage* Match::walk0 = nullptr;
GeometryImage* Match::walk1 = nullptr;

// Matched onto itself, every pixel stays near its own point: the rest term makes the identity a fixed
// point of the regulariser, and what drifts is the discrete correspondence's pull towards the targets'
// samples at the coarse levels. At 65² pixels lie ~2 cm apart on the body; measured mean 1.7 mm (0.65 mm
// at 257², scripts/bench-match).
TEST_F(Match, SelfMatchStaysPut) {
  MatchReport report;
  auto matched = run(*walk0, *walk0, report);
  Error e = material_error(matched, *walk0);
  std::cout << "self: mean " << 1000 * e.mean << " mm, p95 " << 1000 * e.p95 << " mm\n";
  EXPECT_LT(e.mean, 0.0025);
  EXPECT_LT(Eigen::AngleAxisd(report.rotation).angle(), 0.01);
  EXPECT_EQ(report.flips, 0);
}

// The same surface with its sphere map turned by 60° about a skew axis: the rotation search finds the
// turn. Measured: rotation within 0.33°, mean 11.7 mm at this 65² size, where a pixel of a limb spans
// centimetres and the turned image samples the surface between the source's pixels (scripts/bench-match
// measures 257²).
TEST_F(Match, RotatedSphereMapIsFound) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  GeometryImage turned = frame_image(*actor, "walk", 0, 65, turn);
  MatchReport report;
  auto matched = run(*walk0, turned, report);
  Error e = material_error(matched, turned);
  const double off = Eigen::AngleAxisd(report.rotation * turn.transpose()).angle();
  std::cout << "rotated: rotation off by " << off * 180 / M_PI << "°, mean " << 1000 * e.mean << " mm, p95 "
            << 1000 * e.p95 << " mm\n";
  EXPECT_LT(off, 2 * M_PI / 180);
  EXPECT_LT(e.mean, 0.014);
}

// Two frames of the walk: the match is far better than the pixels' own correspondence (independent
// sphere maps), no triangle is inverted at any level, and the seams hold exactly in every channel.
// Measured mean 22 mm at 65² (540 mm unmatched).
TEST_F(Match, ConsecutiveFramesWithoutFlipsAndWithSeams) {
  MatchReport report;
  auto matched = run(*walk1, *walk0, report);
  Error e = material_error(matched, *walk0), before = material_error(*walk1, *walk0);
  std::cout << "walk 1 onto 0: mean " << 1000 * e.mean << " mm, p95 " << 1000 * e.p95 << " mm (unmatched "
            << 1000 * before.mean << " mm)\n";
  EXPECT_LT(e.mean, 0.027);
  EXPECT_LT(e.mean, before.mean / 10);
  for (const auto& l : report.levels) EXPECT_EQ(l.flips, 0) << "level " << l.level;
  EXPECT_EQ(matched.attributes.at("match:flips"), "0");
  const int N = matched.size;
  for (int i = 0; i < N * N; ++i) {
    const auto m = static_cast<std::size_t>(octahedral_mirror(i, N));
    const auto p = static_cast<std::size_t>(i);
    ASSERT_EQ(matched.position[p], matched.position[m]) << i;
    ASSERT_EQ(matched.normal[p], matched.normal[m]) << i;
    for (const auto& [name, values] : matched.channels) ASSERT_EQ(values[p], values[m]) << name << " " << i;
  }
  for (const char* c : {"S.X", "S.Y", "S.Z", "M.X", "M.Y", "M.Z"}) EXPECT_TRUE(matched.channels.count(c)) << c;
}

std::string bytes_of(const GeometryImage& image, const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("gv-match-" + std::to_string(getpid()) + name);
  write_geometry_image(image, path.string());
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  fs::remove(path);
  return s.str();
}

TEST_F(Match, SameBytesForOneAndTwoThreads) {
  std::string one, two;
  for (unsigned threads : {1u, 2u}) {
    Context c;
    c.threads = threads;
    ScopedContext scope(c);
    MatchReport report;
    (threads == 1 ? one : two) = bytes_of(run(*walk1, *walk0, report), std::to_string(threads) + ".exr");
  }
  EXPECT_EQ(one, two);
}

// The subject turned 180° about the vertical: compared as it stands it would be matched front to back;
// among the yaw hypotheses the turn is found and the match is as good as the unturned one.
TEST_F(Match, TurnedRoundIsFoundByTheYawSearch) {
  GeometryImage turned = *walk0;
  const Eigen::Matrix3f half_turn = Eigen::AngleAxisf(float(M_PI), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  for (auto& p : turned.position) p = half_turn * p;
  for (auto& n : turned.normal) n = half_turn * n;
  MatchOptions options;
  options.yaw_search = 4;
  MatchReport report;
  auto matched = run(turned, *walk0, report, options);
  Error e = material_error(matched, *walk0);
  std::cout << "turned round: yaw " << report.yaw * 180 / M_PI << "°, mean " << 1000 * e.mean << " mm\n";
  EXPECT_NEAR(report.yaw, M_PI, 1e-9);
  EXPECT_LT(e.mean, 0.0025);
}

// A 255² pair (the paper's size) is matched at 257² and written back at 255², seams exact. Measured mean
// 11.8 mm.
TEST_F(Match, PaperSize255) {
  GeometryImage a = frame_image(*actor, "walk", 0, 255), b = frame_image(*actor, "walk", 1, 255);
  MatchReport report;
  auto matched = run(b, a, report);
  EXPECT_EQ(matched.size, 255);
  Error e = material_error(matched, a);
  std::cout << "255: mean " << 1000 * e.mean << " mm\n";
  EXPECT_LT(e.mean, 0.015);
  for (int i = 0; i < 255 * 255; ++i)
    ASSERT_EQ(matched.position[static_cast<std::size_t>(i)], matched.position[static_cast<std::size_t>(octahedral_mirror(i, 255))]);
}

std::string refusal(const GeometryImage& source, const GeometryImage& target, const GeometryImage* init = nullptr) {
  MatchReport report;
  try {
    NamedImage named{init ? *init : source, "init.exr"};
    match_images({source, "source.exr"}, {target, "target.exr"}, {}, report, init ? &named : nullptr);
  } catch (const gv::Error& e) {
    return e.file() + ": " + e.reason();
  }
  return "accepted";
}

TEST_F(Match, BadInputsAreRefused) {
  GeometryImage seam = *walk0;
  seam.position[5] += Eigen::Vector3f(0.01f, 0, 0);
  EXPECT_NE(refusal(seam, *walk1).find("source.exr: the seams do not hold"), std::string::npos);

  GeometryImage inside_out = *walk0;
  for (auto& p : inside_out.position) p.x() = -p.x();
  EXPECT_NE(refusal(*walk1, inside_out).find("target.exr: inside-out surface"), std::string::npos);

  GeometryImage nan = *walk0;
  nan.normal[70] = Eigen::Vector3f(NAN, 0, 0);
  EXPECT_NE(refusal(nan, *walk1).find("source.exr: normal at row 1, column 5 is not finite"), std::string::npos);

  GeometryImage odd;
  odd.size = 11;
  odd.position.assign(121, Eigen::Vector3f::Zero());
  EXPECT_NE(refusal(odd, *walk1).find("size 11"), std::string::npos);

  MatchReport report;
  auto onto0 = run(*walk1, *walk0, report);
  EXPECT_NE(refusal(*walk0, *walk1, &onto0).find("init.exr: a match onto another target"), std::string::npos);
  EXPECT_NE(refusal(*walk0, *walk1, walk0).find("init.exr: not a match"), std::string::npos);
}

// A chain along the clip: frame 1 onto frame 0 started from the match of frame 1 itself is at least as
// good, and runs only the finest level.
TEST_F(Match, InitFromAnEarlierMatch) {
  MatchReport first, again;
  auto onto0 = run(*walk1, *walk0, first);
  NamedImage init{onto0, "init.exr"};
  auto chained = match_images({*walk1, "source"}, {*walk0, "target"}, {}, again, &init);
  EXPECT_EQ(again.levels.size(), 1u);
  Error a = material_error(onto0, *walk0), b = material_error(chained, *walk0);
  std::cout << "init: " << 1000 * a.mean << " → " << 1000 * b.mean << " mm\n";
  EXPECT_LT(b.mean, a.mean * 1.1);
  EXPECT_EQ(again.flips, 0);
}

} // namespace
} // namespace gv::match
