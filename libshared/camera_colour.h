#pragma once
// Colour from the cameras for points on a surface (the paper's §3.1): the blend of the cameras that see
// a point, each weighted by the cosine between the surface normal and the direction to the camera,
//   colour(x) = Σ_c w_c · image_c(project_c(x)) / Σ_c w_c,   w_c = max(0, n · (centre_c − x) / |centre_c − x|),
// over the cameras c in which x is visible (libshared/visibility.h: a depth buffer of the mesh), with
// bilinear sampling of the images. gv-mc colours its vertices with it, gv-remesh its geometry-image
// pixels.
//
//   V: #V×3 positions and F: #F×3 vertex indices of the surface that occludes (a mesh, or a geometry
//   image's triangulation); Q: #Q×3 points on it and N: #Q×3 their normals (need not be unit; a zero
//   normal weighs every camera that sees the point alike).
//   images: one 8-bit BGR image per camera, of its camera's size (cv::Mat as Capture::image gives it); an
//   empty Mat leaves its camera out.
//
// Same result whatever the thread count: each point sums its cameras in rig order.
#include "libshared/camera.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

namespace gv {

struct CameraColourOptions {
  double depth_tolerance = 0.01; // world units a point may lie behind the depth buffer and still be seen
  int exclude = -1;              // a camera to leave out (its index), −1 for none
};

struct CameraColour {
  std::vector<Eigen::Vector3f> colour; // #Q RGB in [0, 1] (the images' values / 255); zero where unseen
  std::vector<unsigned char> seen;     // #Q: 1 when some camera saw the point with a positive weight
};

// Throws gv::Error("", "camera NAME: ...") for an image of the wrong size or type, std::invalid_argument
// for shapes that disagree (cameras vs images, Q vs N, F naming a vertex outside V).
CameraColour camera_colour(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images,
                           const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& Q,
                           const Eigen::MatrixX3d& N, const CameraColourOptions& options = {});

} // namespace gv
