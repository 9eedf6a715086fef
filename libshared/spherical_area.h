#pragma once
// The signed area (solid angle) of the spherical triangle a, b, c of unit vectors, after Van Oosterom &
// Strackee: accurate for the slivers marching cubes makes, where the angle-excess formula loses every
// digit. Its sign is that of spherical_orientation.
//
// Vec3: OpenMesh::Vec3d or Eigen::Vector3d (with <Eigen/Geometry>).
#include "libshared/spherical_orientation.h"

#include <cmath>

namespace gv {

template <class Vec3> double spherical_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 2.0 * std::atan2(spherical_orientation(a, b, c), 1.0 + a.dot(b) + b.dot(c) + c.dot(a));
}

} // namespace gv
