#pragma once
// A geometry image seen through a camera, for judging its colour against that camera's own image: the
// image's triangulation (octahedral_triangles) rasterised at the camera's resolution, one sample per
// pixel centre, depth-buffered, colours interpolated with perspective-correct barycentric weights.
//
//   View view = render_view(camera, image);        // image: a geometry image with colours
//   double dB = masked_psnr(view, photo, mask);    // photo: 8-bit BGR; mask: 8-bit, 255 = compared
#include "formats/geometry_image.h"
#include "libshared/camera.h"

#include <opencv2/core.hpp>

namespace gv::remesh {

struct View {
  cv::Mat colour;  // CV_32FC3, RGB in [0, 1]
  cv::Mat covered; // CV_8U, 255 where the surface was drawn
};

// Triangles with a corner behind the camera are left out (the cameras look at the subject from outside).
View render_view(const Camera& camera, const GeometryImage& image);

// PSNR (dB, peak 1) of the view's colour against `photo` over the pixels where `mask` is set; a masked
// pixel the view did not cover counts as black, so a lost limb costs what it should.
double masked_psnr(const View& view, const cv::Mat& photo, const cv::Mat& mask);

} // namespace gv::remesh
