#pragma once
// gv-video's two stages, as a library the tests link: a sequence of geometry images to one geometry
// video and back (formats/geometry_video.h holds the file format).
#include <string>
#include <vector>

namespace gv {

struct EncodeOptions {
  std::vector<std::string> frames; // EXR geometry images, in order
  std::string output;              // CLIP.avi
  double fps = 25;
  bool paper = false;              // 8 bits at 1 cm instead of 16 bits over the clip's box
};

// Two passes over the frames, one in memory at a time: the bounding box and sizes, then the encoding.
void encode_clip(const EncodeOptions& options);

struct DecodeOptions {
  std::string input;    // CLIP.avi
  std::string pattern;  // DIR/%04d.exr: one printf integer conversion
  int start_number = 0; // the first frame's number
};

// Throws gv::UsageError for a pattern without exactly one integer conversion or not ending in .exr.
void check_frame_pattern(const std::string& pattern);
std::string frame_path(const std::string& pattern, int number);

// Writes every frame atomically; on failure removes the frames it wrote. Returns the frame count.
int decode_clip(const DecodeOptions& options);

} // namespace gv
