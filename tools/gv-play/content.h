#pragma once
// What the player shows, decoded once at load: a motion graph (or one geometry video as a graph of one
// cyclic clip with the root at rest) and, per clip and transition, every frame's quantised positions and
// colours exactly as the video stores them, ready for texture arrays.
#include "formats/geometry_video.h"
#include "formats/motion_graph.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace gv {

struct SegmentFrames {
  std::string video;             // path, for messages
  GeometryVideoHeader header;
  std::vector<std::uint16_t> geometry; // frames·N·N·3 quantised values, row-major per frame
  std::vector<std::uint8_t> colour;    // frames·N·N·3, 0..255
  Eigen::AlignedBox3d bounds;    // of every frame's positions, clip coordinates
};

struct PlayContent {
  MotionGraph graph;
  bool single_video = false;
  int size = 0;                        // N of every video
  std::vector<SegmentFrames> segments; // as GraphPlayback::segments(): clips, then transitions
};

// Reads a motion graph (.json) or one geometry video (.avi). Every video's header is checked before any
// is decoded: all of one size and with the frame count the graph gives. Throws gv::Error naming the file.
PlayContent load_content(const std::string& path);

} // namespace gv
