#pragma once
// How a motion graph's root motion places frames on the floor (DESIGN.md §3): a root pose as a placement
// in the ground plane (a shift in x, y of a z-up frame and a turn about z; the height stays with the
// geometry), and the step a clip's root takes after a frame. gv-play places the frame entered at a switch
// with them, so gv-blend, which makes the frames on either side of a switch alike, places them the same way.
#include "formats/motion_graph.h"

#include <Eigen/Geometry>

namespace gv {

// `r` in a z-up frame (the player's world, or gv-blend's floor frame).
Eigen::Isometry3d floor_pose(const RootPose& r);

// The root's own motion from frame f to the next: floor_pose(root[f])⁻¹ · floor_pose(root[f + 1]); past
// the last frame the last step is repeated; identity for a clip of one frame.
Eigen::Isometry3d step_after(const std::vector<RootPose>& root, int f);

} // namespace gv
