#pragma once
// The one triangle rasteriser: a z-buffer of triangles seen through a camera, giving at every pixel the
// nearest triangle, its camera-space depth and its perspective-correct barycentric weights. Visibility
// draws it for its depth, the surface view for colours, gv-synth for its actor.
//
//   Raster r(width, height, pixel, depth, triangles, drawn);
//   int f = r.triangle(x, y);               // -1 where no triangle covers the pixel
//   Eigen::Vector3d w = r.weights(x, y);    // of f's corners, summing to 1 (only where f >= 0)
//
// pixel: #V image positions, pixel centres at integer coordinates; depth: #V camera-space z (> 0 for the
// corners of a drawn triangle); triangles: #F corner indices, either orientation; drawn: #F flags, empty
// for all (a caller leaves out what lies behind its near plane or faces away).
//
// Coverage rule: one sample per pixel, at its centre (x, y). A triangle covers the centre when its three
// screen-space barycentric weights there are all >= -slack, w0 and w1 being the edge functions of the
// edges opposite corners 0 and 1 over twice the area and w2 = 1 - w0 - w1. Triangles are closed: a centre
// on an edge may belong to both triangles that share it, and the depth test decides (the nearer, or the
// first drawn at equal depth). With slack = 0 rounding decides for a centre exactly on an edge, and one
// on a shared edge may fall through both neighbours; a slack of 1e-9 (Visibility's) closes such pinholes
// where covering a centre twice costs nothing. Triangles of area under 1e-12 square pixels are not drawn.
// Depth is interpolated in 1/z, so weights and depth are exact for a pinhole camera; with lens distortion
// the corners are projected exactly and the triangles between them drawn straight.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace gv {

class Raster {
public:
  // Throws std::invalid_argument when a triangle names a corner outside pixel/depth or drawn is neither
  // empty nor #F long.
  Raster(int width, int height, std::vector<Eigen::Vector2d> pixel, std::vector<double> depth,
         std::vector<std::array<int, 3>> triangles, const std::vector<bool>& drawn = {}, double slack = 0);

  int width() const { return width_; }
  int height() const { return height_; }
  // The nearest triangle at pixel (x, y), or -1.
  int triangle(int x, int y) const { return triangle_[at(x, y)]; }
  // Its camera-space depth; +inf where no triangle is drawn.
  float depth(int x, int y) const { return depth_[at(x, y)]; }
  // Perspective-correct barycentric weights of triangle(x, y)'s corners at the pixel centre.
  Eigen::Vector3d weights(int x, int y) const;
  const std::array<int, 3>& corners(int f) const { return triangles_[static_cast<std::size_t>(f)]; }

private:
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x); }
  void draw(int f, double slack);

  int width_, height_;
  std::vector<Eigen::Vector2d> pixel_;
  std::vector<double> corner_depth_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<float> depth_;
  std::vector<int> triangle_;
};

} // namespace gv
