#pragma once
// The colour of every pixel of a geometry image from the capture's cameras (libshared/camera_colour.h,
// the image's own triangulation as the occluder), the pixels no camera saw filled by multiresolution
// blending (colour_fill.h).
#include "formats/geometry_image.h"
#include "libshared/camera.h"

#include <opencv2/core.hpp>

#include <vector>

namespace gv::remesh {

// Sets image.colour; returns how many pixels some camera saw. `exclude`: a camera left out (−1: none).
long colour_from_cameras(GeometryImage& image, const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images,
                         int exclude = -1);

} // namespace gv::remesh
