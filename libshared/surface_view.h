#pragma once
// A coloured triangle surface seen through a camera, for judging its colour against that camera's own
// photograph: the triangles rasterised at the camera's resolution (libshared/raster.h), colours
// interpolated with the raster's perspective-correct barycentric weights. gv-remesh's benches
// see a geometry image through it (its octahedral_triangles), the reconstruction bench and tests gv-mc's
// coloured meshes.
//
//   SurfaceView view = render_surface(camera, mesh);  // mesh: MeshArrays with V, F and C
//   double dB = masked_psnr(view, photo, mask);    // photo: 8-bit BGR; mask: 8-bit, 255 = compared
#include "libshared/camera.h"
#include "libshared/mesh.h"
#include "libshared/mesh_arrays.h"

#include <opencv2/core.hpp>

namespace gv {

struct SurfaceView {
  cv::Mat colour;  // CV_32FC3, RGB in [0, 1]
  cv::Mat covered; // CV_8U, 255 where the surface was drawn
};

// The arrays' V, F and C (RGB in [0, 1] per vertex). Positions are projected at single precision, the
// precision of the geometry images it draws, so that a mesh and its image are seen alike. Triangles with
// a corner behind the camera are left out (the cameras look at the subject from outside).
SurfaceView render_surface(const Camera& camera, const MeshArrays& mesh);

// A mesh with its vertex colours (gv-mc's), the same way (through mesh_arrays).
SurfaceView render_mesh(const Camera& camera, const Mesh& mesh);

// PSNR (dB, peak 1) of the view's colour against `photo` over the pixels where `mask` is set; a masked
// pixel the view did not cover counts as black, so a lost limb costs what it should.
double masked_psnr(const SurfaceView& view, const cv::Mat& photo, const cv::Mat& mask);

} // namespace gv
