#pragma once
// The calibration files of the public data sets in ../shared/data, each read into a Rig (formats/rig.h).
// A calibration states no image size: each reader gives its cameras the data set's own, and gv-import,
// which knows where a set keeps its images, takes every camera's from its first image.
#include "formats/rig.h"

#include <Eigen/Core>

#include <string>

namespace gv {

// Middlebury `*_par.txt`: count, then `name.png k11..k33 r11..r33 t1 t2 t3` per line; P = K[R|t]. The
// cameras are named after their images' stems and are 640×480, the data sets' size.
Rig read_middlebury_par(const std::string& path);
// Tsinghua dome `calibParams*.txt`: per camera an index, K (3 rows), two radial coefficients (k1 k2),
// [R|t] (3 rows of 4); cameras camNN, 1024×768. The world is camera 0's frame: up is estimated as the
// normal of the camera ring, units "dm", and the floor is at the feet that the data set's README gives.
// The rig's comment says so, its last line where the floor is (gv-import, which has the silhouettes,
// carves a better floor and says so there).
Rig read_tsinghua_calib(const std::string& path);
// One 3×4 projection matrix per camera (the MIT set's Camera<c>.Pmat.cal: 3 lines of 4 numbers),
// decomposed into K (positive diagonal), R (a rotation) and t with K[R|t] = P up to scale.
Camera camera_from_projection(const Eigen::Matrix<double, 3, 4>& P, const std::string& name, int width,
                              int height, const std::string& file);
Eigen::Matrix<double, 3, 4> read_projection_matrix(const std::string& path);
// The MIT set's calibration folder: Camera1.Pmat.cal, Camera2.Pmat.cal, ... as cameras cam1, cam2, ...,
// 1600×1200; metres, y up, floor y = 0.
Rig read_mit_calibration(const std::string& dir);

} // namespace gv
