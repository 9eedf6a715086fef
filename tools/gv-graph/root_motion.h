#pragma once
// The root motion of a clip, measured on its surface: per frame where the body stands on the ground and
// which way it faces. The root is the centre of the trunk (the surface between the hips and the chest,
// within the hips' half-width of its centre). The heading is where the root travels over a cycle when
// it goes at walking speed, and when it stands, the normal of the trunk's wide side, turned to where the
// feet point and averaged over a cycle. Positions are left unsmoothed so that the root's own sway and
// surge stay in it: the feet stay where they are when the player places the body by it.
#include "formats/motion_graph.h"
#include "tools/gv-graph/clip_samples.h"

#include <vector>

namespace gv::graph {

// The clip's standing height: the median over frames of the highest point above the floor.
double body_height(const ClipSamples& clip);

// One pose per frame, in the floor frame (z: the trunk centre's height), heading in radians about up,
// 0 facing the floor frame's +x. Headings are continuous over the clip (not wrapped to ±π), averaged over
// each of `windows` (frames) in turn: the motion's cycle, or the cycles of the motions it goes between;
// the travel is taken over the first.
std::vector<RootPose> root_motion(const ClipSamples& clip, const std::vector<int>& windows);

// The root's ground velocity at frame f in its own heading frame (forward, left), metres a second.
Eigen::Vector2d root_velocity(const std::vector<RootPose>& root, int f, double fps);

} // namespace gv::graph
