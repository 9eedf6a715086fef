#pragma once
// gv-blend's whole run, the paper's §5 on a motion graph found by gv-graph: each cyclic clip cut to its
// cycle and made seamless (its last frames blended with the frames before its start, or, when the clip
// starts on the cycle, its first frames with the frames after its end), and each transition's first
// frames blended with the clip it leaves and its last frames with the clip it enters, over
// --blend-frames frames (the paper's 5) of matched geometry images. The root motion is blended with the
// geometry. The result is a motion graph whose every video is gv-blend's, beside it in a folder named
// after it (graph.json → graph/walk.avi), with leave and enter frames counted in the cut clips.
#include "formats/motion_graph.h"
#include "libshared/spherical_matching.h"
#include "tools/gv-blend/frame_blend.h"

#include <string>

namespace gv::blend {

enum class Ease { linear, smooth };

struct BlendOptions {
  std::string input;         // graph.json from gv-graph
  std::string output;        // the blended graph.json
  std::string rig;           // cameras.yaml for up and floor; empty: z up, floor z = 0
  int blend_frames = 5;      // per join (0: auto, as many as the join's cut needs); fewer where a clip has fewer to give
  Method method = Method::match;
  Ease ease = Ease::linear;
  // The frames blended have their roots taken out, so their positions compare as they are: the matching
  // keeps them instead of comparing each surface about its centroid, which moves with the pose.
  match::MatchOptions match = [] {
    match::MatchOptions m;
    m.keep_centroids = true;
    return m;
  }();
};

// The weight of the clip joined at the j-th of n blended frames, rising from the frame shown before the
// blend (0) to the frame shown after it (1): (j + 1)/(n + 1), or its smoothstep.
double blend_weight(int j, int n, Ease ease);

// Writes the videos and the graph, which appear together or not at all (the videos' folder and the graph
// are each written beside themselves and renamed into place, one after the other), and returns the graph.
// Throws gv::Error naming the file at fault, gv::UsageError for bad options.
MotionGraph blend_graph(const BlendOptions& options);

} // namespace gv::blend
