#pragma once
// Spherical triangles on the unit sphere, as the embedding tests and the density energy see them.
#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <cmath>

namespace gv::sphmap {

using Vec3 = OpenMesh::Vec3d;

// det[a, b, c]: positive when the spherical triangle a, b, c turns counter-clockwise seen from outside.
// The map is an embedding exactly when every face has a positive orientation and the areas sum to 4π.
inline double orientation(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

// Moves and insertions keep every face's orientation above this, far above the rounding error of the
// triple product of unit vectors, so that the sign is the same whichever corner the test starts from.
inline constexpr double kMinOrientation = 1e-14;

// Signed area (solid angle) of the spherical triangle, after Van Oosterom & Strackee: accurate for the
// slivers marching cubes makes, where the angle-excess formula loses every digit.
inline double spherical_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 2.0 * std::atan2(orientation(a, b, c), 1.0 + dot(a, b) + dot(b, c) + dot(c, a));
}

} // namespace gv::sphmap
