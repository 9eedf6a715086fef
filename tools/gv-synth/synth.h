#pragma once
// gv-synth's whole run: films the seed's actor performing each motion with the studio rig and writes
// the capture tree of DESIGN.md §3 plus its ground truth:
//   DIR/cameras.yaml
//   DIR/<motion>/<camera>/<frame>.png
//   DIR/truth/<motion>/<frame>.ply              the true surface, "material" = rest-pose position
//   DIR/truth/<motion>/mask/<camera>/<frame>.png
//   DIR/truth/<motion>/motion.json              root and heading per frame, heel strikes, cycle
//   DIR/truth/synth.json                        what was filmed (the settings and the actor)
// The tree is built beside DIR and renamed onto it, so it appears whole or not at all.
#include "tools/gv-synth/performance.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gv::synth {

struct SynthOptions {
  std::string output;
  int cameras = 10;
  int width = 720, height = 576;
  int frames = 0;                   // per motion; 0 = each motion's natural length
  std::vector<std::string> motions; // empty = all
  std::uint64_t seed = 1;
  double distortion = 0;            // k1 of every camera
  double grid_step = 0.015;         // metres between the skin's marching-tetrahedra samples
  int supersampling = 3;            // samples per pixel along each axis
  Performance performance = Performance::exact; // how the actor performs the motions (performance.h)
  bool force = false;               // replace DIR even if it holds another capture
};

// Throws gv::UsageError for settings out of range, gv::Error for an output that cannot be written.
void synthesize(const SynthOptions& options);

} // namespace gv::synth
