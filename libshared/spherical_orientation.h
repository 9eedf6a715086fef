#pragma once
// The orientation of a spherical triangle: det[a, b, c] for unit vectors a, b, c, positive when the
// triangle turns counter-clockwise seen from outside the sphere. A map onto the sphere is an embedding
// exactly when every face has a positive orientation and the areas sum to 4π (sphere_embedding.h).
//
// Computed as a · ((b − a) × (c − a)), the same determinant, so that the rounding error scales with the
// triangle's edges and not with the unit vectors: limbs put triangles of 1e-17 sr on the sphere, far below
// the error of the plain triple product a · (b × c), which then gets the sign of noise.
//
// Vec3: OpenMesh::Vec3d or Eigen::Vector3d (with <Eigen/Geometry>); both give the same bits, the sums
// being taken in the same order.
namespace gv {

template <class Vec3> double spherical_orientation(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, w = c - a;
  return a.dot(u.cross(w));
}

} // namespace gv
