// gv-testgen synth-clip N DIR [exact|varied] MOTION[:FRAMES]...: gv-synth's actor (seed 1) performing
// each motion (exactly unless told varied, as gv-synth --performance), filmed straight into
// DIR/MOTION.avi as N² geometry images of its true surface (tests/graph/synth_clip.h); FRAMES (default:
// the motion's natural length) frames each. The inputs of gv-graph's golden cases.
#include "tests/graph/synth_clip.h"
#include "tests/testgen/testgen.h"

#include "libshared/error.h"

#include <filesystem>

namespace {

int synth_clip(const std::vector<std::string>& args) {
  if (args.size() < 3) throw gv::UsageError("synth-clip N DIR [exact|varied] MOTION[:FRAMES]...");
  int N = std::stoi(args[0]);
  if (N < 9 || N > 257) throw gv::UsageError("synth-clip: N must be 9..257");
  std::filesystem::create_directories(args[1]);
  const gv::graph::testing::SynthStudio studio = gv::graph::testing::synth_studio(1, 0.025);
  std::size_t first = 2;
  gv::synth::Performance performance = gv::synth::Performance::exact;
  if (args[2] == "exact" || args[2] == "varied") performance = gv::synth::parse_performance(args[first++]);
  for (std::size_t i = first; i < args.size(); ++i) {
    std::string name = args[i];
    int frames = 0;
    if (auto colon = name.find(':'); colon != std::string::npos) {
      frames = std::stoi(name.substr(colon + 1));
      name = name.substr(0, colon);
    }
    gv::synth::Motion m = gv::synth::make_motion(studio.actor, name, 1, frames, performance);
    gv::graph::testing::write_synth_clip(studio, m, N, (std::filesystem::path(args[1]) / (name + ".avi")).string());
  }
  return 0;
}

} // namespace

GV_TESTGEN("synth-clip", "N DIR MOTION[:FRAMES]...", synth_clip);
