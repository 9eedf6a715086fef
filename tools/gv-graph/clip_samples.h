#pragma once
// A geometry video as the motion stages see it: per frame, surface samples in the floor frame
// (floor_frame.h) with the area each stands for, so that every measure is a measure of the surface and
// not of how its parameterization spreads pixels over it. No correspondence between frames is assumed:
// the clips of a real capture are parameterized frame by frame.
#include "libshared/floor_frame.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gv::graph {

struct FrameSamples {
  std::vector<Eigen::Vector3f> point; // floor frame: ground x, ground y, height
  std::vector<float> area;            // m² of surface per point; sums to the frame's area
};

struct ClipSamples {
  std::string name;  // the clip's name: the video's file name without .avi
  std::string path;  // the video
  double fps = 25;
  int size = 0;      // N of its geometry images
  std::vector<FrameSamples> frames;
};

// The samples of a grid of positions (N×N, row-major): the grid's corners every `stride` pixels, each
// carrying a quarter of the area of the stride×stride cells around it (each cell as two triangles).
FrameSamples frame_samples(const std::vector<Eigen::Vector3f>& position, int size, int stride,
                           const FloorFrame& floor);

// Reads a geometry video; at most about 129² samples per frame whatever its size. Throws gv::Error
// naming the video for a damaged or empty one.
ClipSamples read_clip_samples(const std::string& path, const FloorFrame& floor);

} // namespace gv::graph
