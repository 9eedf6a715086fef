#pragma once
// A rig: the calibrated cameras of a capture, in cameras.yaml (OpenCV FileStorage YAML, DESIGN.md §3),
// plus which way is up and where the floor is. Readers convert the public calibrations of
// ../shared/data into it.
#include "libshared/camera.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gv {

struct Rig {
  std::vector<Camera> cameras;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ(); // unit world direction that points up
  double floor = 0;                              // the floor is {X : up·X = floor}
  std::string units = "m";                       // world unit ("m"; "dm" etc. for converted sets)
  std::string comment; // why up, floor or units are what they are, when inferred; YAML comment lines
  // Index of the camera with this name; throws gv::Error(file, ...) when there is none.
  int index(const std::string& name, const std::string& file = "") const;
};

// cameras.yaml: `cameras` is a sequence of maps with name, width, height, K, dist, R, t; `up`, `floor`
// and `units` are optional. Every value is checked (finite K with positive focal lengths, R a rotation
// to 1e-5, positive sizes, unique names): gv::Error(path, reason) otherwise.
Rig read_rig(const std::string& path);
// Writes atomically; provenance in a comment. Byte-stable for the same rig.
void write_rig(const Rig& rig, const std::string& path);

// Middlebury `*_par.txt`: count, then `name.png k11..k33 r11..r33 t1 t2 t3` per line; P = K[R|t].
// Image sizes are read from the PNGs beside the file when present (else 640×480, the data sets' size).
Rig read_middlebury_par(const std::string& path);
// Tsinghua dome `calibParams*.txt`: per camera an index, K (3 rows), two radial coefficients (k1 k2),
// [R|t] (3 rows of 4). Image size from images/ beside it when present (else 1024×768). The world is
// camera 0's frame: up is estimated as the normal of the camera ring, the floor as the lowest point of a
// coarse visual hull of silhouettes/ beside it, units "dm"; the rig's comment says so.
Rig read_tsinghua_calib(const std::string& path);
// One 3×4 projection matrix per camera (the MIT set's Camera<c>.Pmat.cal: 3 lines of 4 numbers),
// decomposed into K (positive diagonal), R (a rotation) and t with K[R|t] = P up to scale.
Camera camera_from_projection(const Eigen::Matrix<double, 3, 4>& P, const std::string& name, int width,
                              int height, const std::string& file);
Eigen::Matrix<double, 3, 4> read_projection_matrix(const std::string& path);
// The MIT set's calibration folder: Camera1.Pmat.cal, Camera2.Pmat.cal, ... as cameras cam1, cam2, ...;
// metres, y up, floor y = 0. Image size from ../silhouettes/Silhouette<c>_0000.png when present (else
// 1600×1200).
Rig read_mit_calibration(const std::string& dir);

// Checks one camera's values; throws gv::Error(file, "camera NAME: reason").
void check_camera(const Camera& camera, const std::string& file);

} // namespace gv
