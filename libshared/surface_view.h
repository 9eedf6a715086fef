#pragma once
// A coloured triangle surface seen through a camera, for judging its colour against that camera's own
// photograph: the triangles rasterised at the camera's resolution (libshared/raster.h), colours
// interpolated with the raster's perspective-correct barycentric weights. gv-remesh's benches
// see a geometry image through it (its octahedral_triangles), the reconstruction bench and tests gv-mc's
// coloured meshes.
//
//   SurfaceView view = render_surface(camera, positions, colours, triangles);
//   double dB = masked_psnr(view, photo, mask);    // photo: 8-bit BGR; mask: 8-bit, 255 = compared
#include "libshared/camera.h"
#include "libshared/mesh.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace gv {

struct SurfaceView {
  cv::Mat colour;  // CV_32FC3, RGB in [0, 1]
  cv::Mat covered; // CV_8U, 255 where the surface was drawn
};

// positions and colours (RGB in [0, 1]) per vertex; triangles name vertices. Triangles with a corner
// behind the camera are left out (the cameras look at the subject from outside).
SurfaceView render_surface(const Camera& camera, const std::vector<Eigen::Vector3f>& positions,
                           const std::vector<Eigen::Vector3f>& colours,
                           const std::vector<std::array<int, 3>>& triangles);

// A mesh with its vertex colours (gv-mc's), the same way.
SurfaceView render_mesh(const Camera& camera, const Mesh& mesh);

// PSNR (dB, peak 1) of the view's colour against `photo` over the pixels where `mask` is set; a masked
// pixel the view did not cover counts as black, so a lost limb costs what it should.
double masked_psnr(const SurfaceView& view, const cv::Mat& photo, const cv::Mat& mask);

} // namespace gv
