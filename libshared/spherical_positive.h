#pragma once
// A spherical triangle's orientation (spherical_orientation.h) positive by a margin: above
// kSphericalMinSine times the product of its two edges from a (the sine of the angle at a, about). The
// margin lies far above the rounding error, so that the answer is the same whichever corner the test
// starts from; moves and insertions on the sphere (gv-sphmap) keep every face this positive.
//
// Vec3: OpenMesh::Vec3d or Eigen::Vector3d (with <Eigen/Geometry>).
#include "libshared/spherical_orientation.h"

#include <cmath>

namespace gv {

inline constexpr double kSphericalMinSine = 1e-12;

template <class Vec3> bool spherical_positive(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, w = c - a;
  return spherical_orientation(a, b, c) > kSphericalMinSine * std::sqrt(u.dot(u) * w.dot(w));
}

} // namespace gv
