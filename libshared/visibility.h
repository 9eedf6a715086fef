#pragma once
// Exact visibility of the points of a triangle mesh from one camera: the mesh is rasterised into a depth
// buffer at the camera's resolution (libshared/raster.h, with a slack that closes pinholes on shared edges),
// and a point is seen when it lies in front of the camera, inside the image, and no deeper than the
// buffer at its pixel plus a tolerance.
//
//   Visibility v(camera, V, F);        // V: #V×3 positions, F: #F×3 vertex indices (any orientation)
//   bool seen = v.visible(X, 0.01);    // tolerance in world units
//
// With lens distortion the corners are projected exactly and the triangles between them drawn straight,
// which is exact in the limit of small triangles (a mesh of 1 cm voxels seen from metres away).
// Triangles with a corner behind the camera are left out: the cameras of a capture look at the subject
// from outside it.
#include "libshared/camera.h"
#include "libshared/raster.h"

#include <Eigen/Core>


namespace gv {

class Visibility {
public:
  // Throws std::invalid_argument when F names a vertex outside V.
  Visibility(const Camera& camera, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

  // Camera-space depth (z) of the nearest surface at pixel (x, y); +inf where the mesh is not drawn.
  float depth(int x, int y) const { return raster_.depth(x, y); }
  // The point X is seen: in front, projecting inside the image, and at most `tolerance` behind the
  // nearest surface at its nearest pixel (a pixel that the mesh does not cover, at a silhouette edge,
  // hides nothing).
  bool visible(const Eigen::Vector3d& X, double tolerance) const;

  const Camera& camera() const { return camera_; }

private:
  Camera camera_;
  int width_ = 0, height_ = 0;
  Raster raster_;
};

} // namespace gv
