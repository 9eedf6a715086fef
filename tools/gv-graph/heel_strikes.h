#pragma once
// Heel strikes, from the surface alone: per frame the lowest points of each foot (the surface below
// knee height, on the left or right of the root's heading), and a strike where a foot's lowest point
// comes down onto the floor it stands on, having been above it the frame before. The floor is the
// lowest that foot gets in the clip, so a reconstruction that puts the soles a little above or below
// the rig's floor finds the same strikes.
#include "formats/motion_graph.h"
#include "tools/gv-graph/clip_samples.h"

#include <array>
#include <vector>

namespace gv::graph {

// How far above its floor (the lowest it gets in the clip) a foot still stands on it, per metre of
// standing height (1 cm for 1.75 m: the sole's sampling and the floor's shadow in a reconstruction are
// finer than that).
inline constexpr double kContact = 0.01 / 1.75;

struct FootTrack {
  std::vector<double> lowest;          // per frame, height of the foot's lowest point (∞: no foot seen)
  std::vector<Eigen::Vector2d> ground; // per frame, where its lowest points are on the floor
};

// The two feet, left (0) and right (1), of every frame.
std::array<FootTrack, 2> foot_tracks(const ClipSamples& clip, const std::vector<RootPose>& root, double height);

// Frames where each foot strikes. In a clip whose cycle starts at frame 0 and ends at `cycle_end`,
// frame 0 follows cycle_end; otherwise (cycle_end < 0) nothing is known before frame 0 and no strike is
// found there.
std::array<std::vector<int>, 2> heel_strikes(const std::array<FootTrack, 2>& feet, int cycle_end, double height);

} // namespace gv::graph
