#pragma once
// Where one clip may be left for the first frame of another, or entered from the last frame of one: the
// frames of the clip that the other's first (last) frames stand for, chosen by the shape-and-motion
// distance over a window of frames (shape_histogram.h), among the frames that put both clips' heel
// strikes of the same foot in step (the paper's alignment) when both have strikes, among all frames when
// one has none (idle, a kick).
#include "tools/gv-graph/cycle.h"
#include "tools/gv-graph/shape_histogram.h"

#include <array>
#include <limits>
#include <vector>

namespace gv::graph {

// A clip as the joins see it; frames of a cyclic clip run round its cycle.
struct ClipMotion {
  std::vector<FrameDescriptor> frames;
  Cycle cycle;                               // start < 0: not cyclic
  std::array<std::vector<int>, 2> strikes;   // left, right
};

struct Join {
  int frame = -1;      // the leave frame of the clip left, or the enter frame of the clip entered
  double distance = std::numeric_limits<double>::infinity();
  int strike = -1;     // the clip's heel strike the join is in step with; -1 when not aligned on one
  int nearest = -1;    // the frame that stands for the other clip's first (last) frame
};

// Leaving `clip` for `next`: `clip` is left after Join::frame, and next's frame 0 plays instead of the
// frame after it.
Join leave_for(const ClipMotion& clip, const ClipMotion& next, int window);
// Entering `clip` from `previous`: after previous's last frame, `clip` plays from Join::frame.
Join enter_from(const ClipMotion& clip, const ClipMotion& previous, int window);

} // namespace gv::graph
