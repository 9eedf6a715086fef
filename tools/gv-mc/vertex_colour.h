#pragma once
// The mesh's vertex colours from the capture's cameras (the paper's §3.1): each vertex takes the blend
// of the cameras in which it is visible, weighted by the cosine between its normal and the direction to
// the camera (libshared/camera_colour.h). A vertex that no camera sees takes the mean colour of its
// seen neighbours, spread ring by ring, so that no black speck marks an occluded fold.
#include "libshared/camera.h"
#include "libshared/mesh.h"

#include <opencv2/core.hpp>

#include <vector>

namespace gv {

// images: one 8-bit BGR image per camera, in rig order. Returns the number of vertices seen by a camera.
long colour_vertices(Mesh& mesh, const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images);

} // namespace gv
