#pragma once
// A rig: the calibrated cameras of a capture, in cameras.yaml (OpenCV FileStorage YAML, DESIGN.md §3),
// plus which way is up and where the floor is. formats/calibration.h reads the public calibrations of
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

// Checks one camera's values; throws gv::Error(file, "camera NAME: reason").
void check_camera(const Camera& camera, const std::string& file);
// Checks a whole rig: its cameras, unique names, a unit up, a finite floor, units; gv::Error(file, ...).
void check_rig(const Rig& rig, const std::string& file);
// Real calibrations print rotations to six or seven digits (|RᵀR − I| of 1e-5 to 1e-4 is normal): a
// matrix that is a rotation to within 1e-2 is replaced by the nearest rotation (U·Vᵀ of its SVD), with a
// note; one that is off by more, or mirrors, is no rotation at all and check_camera refuses it. Matrices
// already within 1e-5 are kept as they are, so the rigs gv writes read back bit for bit.
void orthonormalise_rotation(Camera& camera, const std::string& file);

} // namespace gv
