#pragma once
// One whole cycle of a cyclic motion: the frames start..end such that playing end and then start again
// looks like any other step of the motion. With frames after the cycle, frame end+1 must look like frame
// start (and the frames around them alike, over a window); a clip that is exactly one cycle has no such
// frame, and its loop from the last frame to the first must be like its own steps from frame to frame.
#include "tools/gv-graph/shape_histogram.h"

#include <limits>
#include <vector>

namespace gv::graph {

struct Cycle {
  int start = -1, end = -1;                                   // -1: none
  double distance = std::numeric_limits<double>::infinity();  // how far the loop is from seamless
  double step = 0;                                            // the clip's median frame-to-frame distance
  int length() const { return end - start + 1; }
};

// The cycle of at least min_length frames whose loop is nearest seamless; of loops within a tenth of a
// step of the best, the shortest (one cycle, not two). `window`: frames either side compared.
Cycle find_cycle(const std::vector<FrameDescriptor>& frames, int min_length, int window);

} // namespace gv::graph
