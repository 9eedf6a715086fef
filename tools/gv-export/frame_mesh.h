#pragma once
// One frame of a geometry video as the triangle mesh gv-export writes. The grid is a level of detail of
// the video (lod_levels: every 2nd pixel of the level before), triangulated as the file and gv-play
// triangulate it (octahedral_triangles: each cell split along the diagonal parallel to its quadrant's
// octahedron edge). A vertex per pixel, so that each has its pixel centre as texture coordinate: the two
// sides of a seam lie at opposite edges of the image, and glTF keeps one texture coordinate per vertex.
// The seam is closed all the same: a border pixel and its twins (the pixels that are one point of the
// sphere) take every value from their representative (octahedral_representative), so that they are one
// point bit for bit, and a consumer that welds by position (Blender's "merge vertices") gets the closed
// mesh of the octahedral grid (octahedral_grid).
#include "formats/geometry_video.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace gv {

// The level n² of an N² clip, shared by every frame of the clip.
struct LevelGrid {
  int N = 0, n = 0;
  int stride = 1;                                     // (N − 1) / (n − 1): level pixel (r, c) is (r, c)·stride
  std::vector<int> source;                            // n·n: the clip's pixel whose values each vertex takes
  std::vector<std::array<std::uint32_t, 3>> triangles; // octahedral_triangles(n), counter-clockwise seen
                                                      // from outside where the map keeps orientation
  std::vector<Eigen::Vector2f> uv;                    // n·n: the pixel's centre in the n×n texture
};

// Throws gv::UsageError when n is not one of lod_levels(N).
LevelGrid level_grid(int N, int n);

struct FrameMesh {
  // Per vertex, the video's own quantised position: the point is header.origin + q·header.step.
  std::vector<std::array<std::uint16_t, 3>> position;
  std::vector<Eigen::Vector3f> normal; // per vertex, unit, pointing out of the surface
  cv::Mat colour;                      // n×n 8-bit BGR, the video's own bytes; empty when it has none
  // The frame's own parameterization reverses orientation (its grid triangles enclose a negative
  // volume): its triangles are to be written reversed. The normals already point outwards.
  bool reversed = false;
};

FrameMesh frame_mesh(const GeometryImage& image, const GeometryVideoHeader& header, const LevelGrid& grid);

// The point of vertex v, in metres.
Eigen::Vector3d frame_point(const FrameMesh& mesh, const GeometryVideoHeader& header, std::size_t v);

} // namespace gv
