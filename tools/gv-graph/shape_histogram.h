#pragma once
// The shape-and-motion distance between two frames of any clips, which needs no correspondence between
// their surfaces (Huang, Hilton & Starck 2009, "Human motion synthesis from 3D video"): each frame's
// surface binned into a cylindrical shape histogram about its root (radius × angle from the heading ×
// height, area-weighted, linearly spread over neighbouring bins so that a small motion makes a small
// change), compared bin by bin, plus the difference of the roots' velocities. Two frames at distance 0
// have the same shape, placed alike about their roots, moving alike.
#include "formats/motion_graph.h"
#include "tools/gv-graph/clip_samples.h"

#include <Eigen/Core>

#include <vector>

namespace gv::graph {

inline constexpr int kRadiusBins = 10, kAngleBins = 12, kHeightBins = 22;
inline constexpr double kRadiusBin = 0.1, kHeightBin = 0.1; // metres

// Fractions of the frame's area, kRadiusBins × kAngleBins × kHeightBins, summing to 1.
using ShapeHistogram = std::vector<float>;

ShapeHistogram shape_histogram(const FrameSamples& frame, const RootPose& root);

// Half the L1 difference: the fraction of the surface that lies elsewhere, 0..1.
double shape_distance(const ShapeHistogram& a, const ShapeHistogram& b);

// What the distance weighs per frame: its histogram and its root's velocity in its own heading frame.
struct FrameDescriptor {
  ShapeHistogram shape;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero(); // m/s, forward and left
};

// The velocity term's weight: a difference of 1 m/s weighs as a tenth of the surface moved.
inline constexpr double kVelocityWeight = 0.1;

double frame_distance(const FrameDescriptor& a, const FrameDescriptor& b);

} // namespace gv::graph
