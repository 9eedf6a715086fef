#pragma once
// gv-graph's whole run: the motion graph of a character from its geometry videos alone (no truth read).
// Each clip named A-B, where A and B are clips too, is a transition from A to B; each one-shot move
// (--one-shot) becomes a transition that leaves and re-enters the cyclic clip most like its ends; every
// other clip is a cyclic state and must hold one whole cycle. Per clip: root motion (root_motion.h),
// heel strikes (heel_strikes.h), its cycle (cycle.h); per transition, where it leaves and enters
// (join.h). The graph JSON (formats/motion_graph.h) carries what was measured.
#include "formats/motion_graph.h"

#include <string>
#include <vector>

namespace gv::graph {

struct GraphOptions {
  std::vector<std::string> inputs;   // geometry videos, or folders of them
  std::string output;                // graph.json
  std::string rig;                   // cameras.yaml for up and floor; empty: z up, floor z = 0
  std::vector<std::string> one_shot; // clip names
  double max_distance = 0.25;        // farthest join or cycle loop accepted
  double min_cycle = 0.4;            // seconds
  int window = 2;                    // frames either side compared
};

// The videos named by the inputs: files as given, folders' *.avi in name order. Throws gv::Error.
std::vector<std::string> clip_paths(const std::vector<std::string>& inputs);

// Throws gv::Error naming the clip at fault, gv::UsageError for bad options.
MotionGraph build_motion_graph(const GraphOptions& options);

} // namespace gv::graph
