#pragma once
// Geometry images on disk: OpenEXR (the library itself, a handful of small shared libraries), square N×N in the octahedral layout
// (libshared/octahedral.h). Channels: P.X P.Y P.Z float32 (world units, metres), N.X N.Y N.Z half,
// R G B half (linear, 0..1). Header attributes: gv:size, gv:level (subdivision level, log2(N−1), or −1
// for 255), gv:units, gv:layout = "octahedral", Software = provenance. Readers accept P.x / Px spellings.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace gv {

struct GeometryImage {
  int size = 0;                          // N
  std::string units = "m";
  std::vector<Eigen::Vector3f> position; // N·N, row-major, row 0 at the top of the image
  std::vector<Eigen::Vector3f> normal;   // N·N or empty
  std::vector<Eigen::Vector3f> colour;   // N·N or empty

  Eigen::Vector3f& P(int row, int col) { return position[static_cast<std::size_t>(row) * size + col]; }
  const Eigen::Vector3f& P(int row, int col) const {
    return position[static_cast<std::size_t>(row) * size + col];
  }
  int level() const; // log2(N−1) for N = 2^k + 1, −1 otherwise
};

GeometryImage read_geometry_image(const std::string& path);
// Writes atomically. Byte-stable for the same image.
void write_geometry_image(const GeometryImage& image, const std::string& path);

} // namespace gv
