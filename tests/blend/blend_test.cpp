// gv-blend on gv-synth's actor (tests/graph/synth_clip.h): clips of the true surface whose frames after the
// first cycle are the same poses again with their spherical maps turned, as two frames of a real capture
// are parameterized differently. A blend of matched frames must keep the surface; a blend pixel by pixel
// (the control) must not; and the cut, the root motion, the seams of every frame and the errors are checked.
#include "tests/graph/synth_clip.h"
#include "tests/scratch_dir.h"
#include "tools/gv-blend/blend.h"
#include "tools/gv-blend/seam.h"
#include "tools/gv-graph/graph.h"

#include "formats/geometry_video.h"
#include "formats/motion_graph.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/octahedral_representative.h"
#include "libshared/stats.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <fstream>
#include <map>

namespace gv::blend {
namespace {

namespace fs = std::filesystem;

const graph::testing::SynthStudio& studio() {
  static const graph::testing::SynthStudio s = graph::testing::synth_studio(1, 0.025);
  return s;
}

fs::path scratch() {
  static const fs::path dir = gv::test::scratch_dir("blend-test");
  return dir;
}

const Eigen::Matrix3d kTurn = Eigen::AngleAxisd(1.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();

// The walk for two cycles less 6 frames (room for one cycle and a blend), each lap's frames turned on the sphere once more than the lap
// before; the jog, and the transition between them. Wherever gv-graph finds the walk's cycle, its loop is
// blended with frames a lap away, parameterized differently.
const fs::path& graph_found() {
  static const fs::path path = [] {
    const synth::Motion walk = synth::make_motion(studio().actor, "walk", 1);
    const synth::Motion longer = synth::make_motion(studio().actor, "walk", 1, walk.cycle * 2 - 6);
    graph::testing::write_synth_clip(studio(), longer, 33, (scratch() / "walk.avi").string(),
                                     walk.cycle, kTurn);
    for (const char* name : {"jog", "walk-jog"})
      graph::testing::write_synth_clip(studio(), synth::make_motion(studio().actor, name, 1), 33,
                                       (scratch() / (std::string(name) + ".avi")).string());
    graph::GraphOptions o;
    o.inputs = {(scratch() / "walk.avi").string(), (scratch() / "jog.avi").string(), (scratch() / "walk-jog.avi").string()};
    o.output = (scratch() / "clips.json").string();
    write_motion_graph(graph::build_motion_graph(o), o.output);
    return fs::path(o.output);
  }();
  return path;
}

std::string blended(Method method, const std::string& name) {
  BlendOptions o;
  o.input = graph_found().string();
  o.output = (scratch() / (name + ".json")).string();
  o.method = method;
  blend_graph(o);
  return o.output;
}

const std::string& matched() {
  static const std::string path = blended(Method::match, "match");
  return path;
}

std::vector<GeometryImage> frames(const std::string& graph_path, const MotionClip& c) {
  GeometryVideoReader reader((fs::path(graph_path).parent_path() / c.video).string());
  std::vector<GeometryImage> out;
  GeometryImage g;
  while (reader.read(g)) out.push_back(g);
  return out;
}

// The seam figure, each crossing's motion measured on the cut's frames (the captured ones).
std::map<std::string, Crossing> seams(const std::string& graph_path, const std::string& cut) {
  std::map<std::string, Crossing> out;
  for (const Crossing& c : measure_seams(graph_path, "", cut)) out[c.name] = c;
  return out;
}

TEST(Blend, CutsTheCycleAndCountsFramesInIt) {
  const MotionGraph found = read_motion_graph(graph_found().string());
  const MotionGraph g = read_motion_graph(matched());
  const MotionClip &walk_in = *found.clip("walk"), &walk = *g.clip("walk");
  const synth::Motion truth = synth::make_motion(studio().actor, "walk", 1);
  ASSERT_EQ(walk_in.frames, truth.cycle * 2 - 6);
  EXPECT_EQ(walk.frames, walk_in.measured.cycle_end - walk_in.measured.cycle_start + 1);
  EXPECT_NEAR(walk.frames, truth.cycle, 1);
  EXPECT_EQ(walk.video, "match/walk.avi");
  EXPECT_EQ(walk.measured.cycle_start, 0);
  EXPECT_EQ(walk.measured.cycle_end, walk.frames - 1);
  ASSERT_EQ(g.transitions.size(), 1u);
  const MotionClip& t = g.transitions[0];
  EXPECT_EQ(t.from, "walk");
  EXPECT_EQ(t.to, "jog");
  ASSERT_EQ(t.leave.size(), 1u);
  EXPECT_LT(t.leave[0], walk.frames);
  EXPECT_EQ(t.frames, found.transitions[0].frames);
  for (const auto* list : {&g.clips, &g.transitions})
    for (const MotionClip& c : *list) EXPECT_EQ(static_cast<int>(frames(matched(), c).size()), c.frames) << c.name;
}

TEST(Blend, EveryFrameKeepsItsSeams) {
  const MotionGraph g = read_motion_graph(matched());
  for (const auto* list : {&g.clips, &g.transitions})
    for (const MotionClip& c : *list)
      for (const GeometryImage& image : frames(matched(), c))
        for (int i = 0; i < image.size * image.size; ++i)
          ASSERT_EQ(image.position[static_cast<std::size_t>(i)],
                    image.position[static_cast<std::size_t>(octahedral_representative(i, image.size))])
              << c.name << " pixel " << i;
}

// The frames before the blend are the input's own; the blended frames lie on the surface the truth has
// there (the same pose a cycle later, turned on the sphere), which a pixel-by-pixel blend tears apart.
TEST(Blend, MatchedBlendKeepsTheSurfacePixelBlendDoesNot) {
  const std::string cut_path = blended(Method::cut, "cut");
  const auto match = seams(matched(), cut_path);
  const auto pixel = seams(blended(Method::pixel, "pixel"), cut_path);
  const auto cut = seams(cut_path, cut_path);
  const Crossing &m = match.at("walk: end → start"), &p = pixel.at("walk: end → start"), &c = cut.at("walk: end → start");
  std::printf("walk loop: matched %.3f, pixel %.3f, cut %.3f (change %.1f / %.1f / %.1f mm)\n", m.ratio(), p.ratio(), c.ratio(),
              m.change * 1000, p.change * 1000, c.change * 1000);
  EXPECT_LE(m.ratio(), 1.3);
  EXPECT_GT(p.ratio(), m.ratio() + 0.2);
  // The middle of the loop's blend mixes two laps of the same pose: matched, the surface stays where it
  // is; pixel by pixel, it does not.
  const MotionGraph found = read_motion_graph(graph_found().string());
  const MotionClip& walk = *found.clip("walk");
  const int s = walk.measured.cycle_start, L = walk.measured.cycle_end - s + 1;
  const int middle = s >= 5 ? L - 3 : 2; // the middle of the 5 blended frames, before the start or after the end
  const GeometryImage input = frames(graph_found().string(), walk)[static_cast<std::size_t>(s + middle)];
  const double kept = surface_change(frames(matched(), *read_motion_graph(matched()).clip("walk"))[static_cast<std::size_t>(middle)], input);
  const std::string pixel_path = (scratch() / "pixel.json").string();
  const double torn = surface_change(frames(pixel_path, *read_motion_graph(pixel_path).clip("walk"))[static_cast<std::size_t>(middle)], input);
  std::printf("the blend's middle frame against the pose's own surface: matched %.1f mm, pixel %.1f mm\n", kept * 1000, torn * 1000);
  EXPECT_LT(kept, 0.25 * m.motion);
  EXPECT_GT(torn, 4 * kept);
  for (const auto& [name, crossing] : match) {
    std::printf("%s: %.3f (%.1f mm over %.1f mm)\n", name.c_str(), crossing.ratio(), crossing.change * 1000, crossing.motion * 1000);
    EXPECT_LE(crossing.ratio(), 1.3) << name;
  }
}

// The root goes on round the loop at the clip's own pace: the player's step from the last frame to the
// first is like the cycle's other steps.
TEST(Blend, RootMotionFlowsRoundTheLoop) {
  const MotionGraph g = read_motion_graph(matched());
  const MotionClip& walk = *g.clip("walk");
  std::vector<double> steps;
  for (int f = 0; f + 1 < walk.frames; ++f)
    steps.push_back((walk.root[static_cast<std::size_t>(f) + 1].position - walk.root[static_cast<std::size_t>(f)].position).norm());
  const double typical = steps[steps.size() / 2];
  for (double s : steps) EXPECT_NEAR(s, typical, 0.5 * typical);
}

// --blend-frames auto gives a join as many frames as its hard cut needs: the kick ends far from the idle's
// pose (its cut is ten times the idle's own motion), the walk flows into walk-jog (about once).
TEST(Blend, AutoLengthGrowsWithTheGap) {
  const fs::path dir = scratch() / "auto";
  fs::create_directories(dir);
  for (const char* name : {"idle", "kick"})
    graph::testing::write_synth_clip(studio(), synth::make_motion(studio().actor, name, 1), 17,
                                     (dir / (std::string(name) + ".avi")).string());
  graph::GraphOptions g;
  g.inputs = {(dir / "idle.avi").string(), (dir / "kick.avi").string()};
  g.one_shot = {"kick"};
  g.output = (dir / "clips.json").string();
  write_motion_graph(graph::build_motion_graph(g), g.output);
  auto lengths = [](const std::string& input, const std::string& output, const std::string& transition) {
    BlendOptions o;
    o.input = input;
    o.output = output;
    o.blend_frames = 0;
    blend_graph(o);
    return stats()["blend"][transition]["blended"].get<std::vector<int>>();
  };
  const std::vector<int> kick = lengths(g.output, (dir / "auto.json").string(), "kick");
  const std::vector<int> walk_jog = lengths(graph_found().string(), (scratch() / "auto.json").string(), "walk-jog");
  std::printf("auto: kick leads in over %d frames and out over %d; walk-jog over %d and %d\n", kick[0], kick[1], walk_jog[0],
              walk_jog[1]);
  EXPECT_GT(kick[1], 5);
  EXPECT_LE(walk_jog[0], 5);
  EXPECT_GT(kick[1], walk_jog[0]);
}

TEST(Blend, SameBytesWhateverTheThreads) {
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string many = matched();
  const std::string one = [&] {
    ScopedContext c([] { Context x = context(); x.threads = 1; return x; }());
    return blended(Method::match, "one-thread");
  }();
  EXPECT_EQ(bytes((scratch() / "one-thread" / "walk-jog.avi").string()), bytes((scratch() / "match" / "walk-jog.avi").string()));
  EXPECT_EQ(bytes((scratch() / "one-thread" / "walk.avi").string()), bytes((scratch() / "match" / "walk.avi").string()));
}

TEST(Blend, RefusesWhatCannotBeBlended) {
  MotionGraph g = read_motion_graph(graph_found().string());
  const fs::path dir = scratch() / "bad";
  fs::create_directories(dir);
  for (const char* name : {"walk.avi", "jog.avi", "walk-jog.avi"}) fs::copy_file(scratch() / name, dir / name, fs::copy_options::overwrite_existing);
  BlendOptions o;
  o.input = (dir / "graph.json").string();
  o.output = (dir / "out.json").string();
  auto reason = [&](const MotionGraph& bad) {
    write_motion_graph(bad, o.input);
    try {
      blend_graph(o);
    } catch (const Error& e) {
      return e.file() + ": " + e.reason();
    }
    return std::string("no error");
  };
  MotionGraph wrong_length = g;
  wrong_length.clips[0].frames -= 1;
  wrong_length.clips[0].root.pop_back();
  EXPECT_NE(reason(wrong_length).find("walk.avi: " + std::to_string(g.clips[0].frames) + " frames, but the graph gives walk"), std::string::npos)
      << reason(wrong_length);
  MotionGraph not_cyclic = g;
  for (MotionClip& c : not_cyclic.clips)
    if (c.name == "jog") c.cyclic = false;
  EXPECT_NE(reason(not_cyclic).find("transitions[0]: jog is not a cyclic clip"), std::string::npos) << reason(not_cyclic);
  fs::remove(dir / "jog.avi");
  EXPECT_NE(reason(g).find("jog.avi"), std::string::npos) << reason(g);
  EXPECT_FALSE(fs::exists(o.output));
  o.blend_frames = 51;
  EXPECT_THROW(blend_graph(o), UsageError);
}

} // namespace
} // namespace gv::blend
