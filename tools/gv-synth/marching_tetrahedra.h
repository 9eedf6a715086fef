#pragma once
// The zero level set of a function sampled on a regular grid, as a closed triangle mesh: each cube is
// split into six tetrahedra along its main diagonal (the same split in every cube, so neighbours agree on
// shared faces) and the piecewise-linear level set is cut out of each. Unlike marching cubes' ambiguous
// cases this always gives a closed 2-manifold, so the topology of the result is the topology of the
// sampled function: a genus-0 body gives a genus-0 mesh.
#include "libshared/mesh.h"

#include <Eigen/Core>

#include <functional>

namespace gv::synth {

struct Grid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double step = 0.01;
  int nx = 0, ny = 0, nz = 0; // grid points per axis
  Eigen::Vector3d point(int i, int j, int k) const { return origin + step * Eigen::Vector3d(i, j, k); }
};

// Triangles of {X : f(X) = 0} with normals pointing towards f > 0 (f < 0 inside). f must be positive on
// the grid's outer faces so that the surface is closed.
Mesh marching_tetrahedra(const Grid& grid, const std::function<double(const Eigen::Vector3d&)>& f);

} // namespace gv::synth
