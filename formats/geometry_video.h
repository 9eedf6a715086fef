#pragma once
// Geometry videos on disk: AVI (libavformat) holding two FFV1 streams of the same N×N size, lossless:
//   stream 0, geometry: gbrp16le, each position channel quantised to 16 bits over the clip's bounding
//     box (step = extent / 65535 per axis), or, in the paper's mode, 8 bits (bgr0) at a fixed 1 cm
//     step (24 bit/pixel; an extent over 2.55 m on an axis is an error). R = X, G = Y, B = Z.
//   stream 1, colour: bgr0, 8 bits per channel (black when the images have none).
// The quantisation is in the AVI's comment tag (RIFF ICMT) as compact JSON, e.g.
//   {"gv":"geometry-video","version":1,"size":257,"level":8,"fps":25,"frames":40,"bits":16,
//    "origin":[…],"step":[…],"units":"m","colour":true}
// Normals are not stored: the reader recomputes them (libshared/geometry_image_normals.h).
// Both ends stream, one frame at a time, so memory stays bounded whatever the clip's length.
#include "formats/geometry_image.h"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace gv {

struct GeometryVideoHeader {
  int size = 0;        // N
  int level = -1;      // as GeometryImage::level()
  double fps = 25;
  int frames = 0;
  int bits = 16;       // per position channel: 16, or 8 in the paper's mode
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(); // position of quantised value 0, per axis
  Eigen::Vector3d step = Eigen::Vector3d::Zero();   // position of value q is origin + q·step
  std::string units = "m";
  bool colour = true;  // false: the images had no colour, the colour stream is black
  std::string provenance; // what made the file (the AVI's software tag, ISFT); the writer writes its run's
};

// The quantisation of a clip whose positions all lie in [lo, hi]: 16 bits over the box, or (paper)
// 8 bits at 1 cm from lo. Throws gv::Error naming `file` when the paper's 2.55 m do not hold the box.
GeometryVideoHeader geometry_video_quantisation(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                                bool paper, const std::string& file);

class GeometryVideoWriter {
public:
  // Opens path's temporary file; header.frames images must follow, each header.size square.
  GeometryVideoWriter(const std::string& path, const GeometryVideoHeader& header);
  ~GeometryVideoWriter();
  GeometryVideoWriter(const GeometryVideoWriter&) = delete;
  GeometryVideoWriter& operator=(const GeometryVideoWriter&) = delete;

  // `source` names the image in errors (a size that differs, a position outside the box).
  void add(const GeometryImage& image, const std::string& source);
  // Flushes the encoders, writes the index and renames the file into place.
  void finish();

private:
  struct State;
  std::unique_ptr<State> state_;
};

// The header alone, without decoding a frame (gv-info).
GeometryVideoHeader read_geometry_video_header(const std::string& path);

class GeometryVideoReader {
public:
  explicit GeometryVideoReader(const std::string& path);
  ~GeometryVideoReader();
  GeometryVideoReader(const GeometryVideoReader&) = delete;
  GeometryVideoReader& operator=(const GeometryVideoReader&) = delete;

  const GeometryVideoHeader& header() const;
  // The next frame, with normals recomputed; false after the last. Throws gv::Error on damage.
  bool read(GeometryImage& image);

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace gv
