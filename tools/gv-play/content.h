#pragma once
// What the player shows, decoded once at load: a motion graph (or one geometry video as a graph of one
// cyclic clip with the root at rest) and, per clip and transition, every frame's quantised positions
// exactly as the video stores them, each with its normal packed beside it, and colours, ready for
// texture arrays.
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
  // frames·N·N·4, row-major per frame: the quantised x, y, z, then the normal (the reader's, from the
  // full-resolution image) in 8 + 8 bits of octahedral encoding (pack_normal).
  std::vector<std::uint16_t> geometry;
  std::vector<std::uint8_t> colour;    // frames·N·N·3, 0..255
  Eigen::AlignedBox3d bounds;    // of every frame's positions, clip coordinates
  // Whether the file's triangles (octahedral_triangles) run counter-clockwise seen from outside, as they
  // do for an orientation-preserving spherical map; judged by the sign of the first frame's volume.
  bool counter_clockwise = true;
};

// A unit normal in 16 bits: the octahedral encoding (the normal over its L1 norm, the lower half folded
// out onto the corners), 8 bits per coordinate, u in the low byte. The vertex shader decodes it.
std::uint16_t pack_normal(const Eigen::Vector3f& n);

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
