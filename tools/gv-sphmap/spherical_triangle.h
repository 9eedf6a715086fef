#pragma once
// Spherical triangles on the unit sphere, as the embedding tests and the energies see them.
#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <cmath>

namespace gv::sphmap {

using Vec3 = OpenMesh::Vec3d;

// det[a, b, c]: positive when the spherical triangle a, b, c turns counter-clockwise seen from outside.
// The map is an embedding exactly when every face has a positive orientation and the areas sum to 4π.
// Computed as a · ((b − a) × (c − a)), the same determinant, so that the rounding error scales with the
// triangle's edges and not with the unit vectors: limbs put triangles of 1e-17 sr on the sphere, far below
// the error of the plain triple product.
inline double orientation(const Vec3& a, const Vec3& b, const Vec3& c) {
  return dot(a, cross(b - a, c - a));
}

// Moves and insertions keep every face's orientation above this fraction of the product of its two edges
// (the sine of the angle at a, about): far above the rounding error, so that the sign is the same whichever
// corner the test starts from.
inline constexpr double kMinSine = 1e-12;

inline bool positive(const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 u = b - a, w = c - a;
  double det = dot(a, cross(u, w));
  return det > kMinSine * std::sqrt(u.sqrnorm() * w.sqrnorm());
}

// Signed area (solid angle) of the spherical triangle, after Van Oosterom & Strackee: accurate for the
// slivers marching cubes makes, where the angle-excess formula loses every digit.
inline double spherical_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 2.0 * std::atan2(orientation(a, b, c), 1.0 + dot(a, b) + dot(b, c) + dot(c, a));
}

} // namespace gv::sphmap
