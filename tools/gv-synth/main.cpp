// gv-synth: films a synthetic actor with a calibrated studio rig and writes a capture tree with its
// ground truth (see synth.h for the layout).
#include "libshared/cli.h"
#include "libshared/error.h"
#include "tools/gv-synth/motion.h"
#include "tools/gv-synth/synth.h"

#include <regex>

namespace {

void parse_size(const std::string& text, gv::synth::SynthOptions& o) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex("([0-9]{1,5})x([0-9]{1,5})")))
    throw gv::UsageError("--size must be WIDTHxHEIGHT, like 720x576, not '" + text + "'");
  o.width = std::stoi(m[1]);
  o.height = std::stoi(m[2]);
}

std::string motion_list() {
  std::string s;
  for (const auto& m : gv::synth::motion_names()) s += (s.empty() ? "" : ", ") + m;
  return s;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-synth", "Film a synthetic actor in a virtual blue-screen studio: a capture tree with ground truth.");
  gv::synth::SynthOptions o;
  std::string size = "720x576", performance = "exact";
  auto& app = cli.app();
  app.add_option("-o,--output", o.output, "Capture folder to write")->required();
  app.add_option("--cameras", o.cameras, "Number of cameras")->capture_default_str();
  app.add_option("--size", size, "Image size WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--frames", o.frames, "Frames per motion (0: one cycle, three if varied, or the whole motion)")->capture_default_str();
  app.add_option("--motions", o.motions, "Motions to film, comma-separated: " + motion_list() + " (default: all)")
      ->delimiter(',');
  app.add_option("--seed", o.seed, "Actor, clothes and timing")->capture_default_str();
  app.add_option("--performance", performance,
                 "exact: whole cycles that join with no blending; varied: as an actor would, each cycle different")
      ->check(CLI::IsMember({"exact", "varied"}))
      ->capture_default_str();
  app.add_option("--distortion", o.distortion, "Radial distortion k1 of every camera")->capture_default_str();
  app.add_option("--grid-step", o.grid_step, "Sample spacing of the actor's skin, metres")->capture_default_str();
  app.add_option("--supersampling", o.supersampling, "Samples per pixel along each axis (antialiasing)")
      ->capture_default_str();
  app.add_flag("--force", o.force, "Replace the output folder even if it holds another capture");
  return cli.run(argc, argv, [&] {
    parse_size(size, o);
    o.performance = gv::synth::parse_performance(performance);
    gv::synth::synthesize(o);
    return 0;
  });
}
