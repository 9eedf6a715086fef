#pragma once
// Geometry images on disk: OpenEXR (the library itself, a handful of small shared libraries), square N×N in the octahedral layout
// (libshared/octahedral.h). Channels: P.X P.Y P.Z float32 (world units, metres), N.X N.Y N.Z half,
// R G B half (linear, 0..1). Header attributes: gv:size, gv:level (subdivision level, log2(N−1), or −1
// for 255), gv:units, gv:layout = "octahedral", Software = provenance. Readers accept P.x / Px spellings.
// Any further channel travels as a named float32 channel (`channels`): material coordinates M.X M.Y M.Z
// (gv-remesh of gv-synth's truth), M.distance (how far a pixel lies from the truth it took them from),
// a match's correspondence S.X S.Y S.Z (gv-match). Any further "gv:NAME" string attribute travels in
// `attributes` under NAME (gv-match's rotation, energy, iterations).
#include "libshared/mesh_arrays.h"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace gv {

struct GeometryImage {
  int size = 0;                          // N
  std::string units = "m";
  std::vector<Eigen::Vector3f> position; // N·N, row-major, row 0 at the top of the image
  std::vector<Eigen::Vector3f> normal;   // N·N or empty
  std::vector<Eigen::Vector3f> colour;   // N·N or empty
  std::map<std::string, std::vector<float>> channels;  // name → N·N values
  std::map<std::string, std::string> attributes;       // NAME of "gv:NAME" → value

  Eigen::Vector3f& P(int row, int col) { return position[static_cast<std::size_t>(row) * size + col]; }
  const Eigen::Vector3f& P(int row, int col) const {
    return position[static_cast<std::size_t>(row) * size + col];
  }
  int level() const; // log2(N−1) for N = 2^k + 1, −1 otherwise
};

// The three channels LAYER.X LAYER.Y LAYER.Z as N·N vectors, or an empty vector when any is missing.
std::vector<Eigen::Vector3f> vector_channels(const GeometryImage& image, const std::string& layer);
// Sets LAYER.X LAYER.Y LAYER.Z from N·N vectors.
void set_vector_channels(GeometryImage& image, const std::string& layer, const std::vector<Eigen::Vector3f>& values);

GeometryImage read_geometry_image(const std::string& path);

// The image's surface as a mesh's arrays: a vertex per pixel (V, and N and C when the image has them) and
// the file's triangulation (octahedral_triangles), mirrored border pixels left as they are.
MeshArrays geometry_image_arrays(const GeometryImage& image);
// Writes atomically. Byte-stable for the same image.
void write_geometry_image(const GeometryImage& image, const std::string& path);

} // namespace gv
