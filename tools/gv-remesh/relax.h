#pragma once
// The regular subdivided octahedron relaxed towards the spherical mesh's sampling density (the paper's
// Eq. 3, after Zhou et al. 2004): each iteration moves every grid vertex s_i by `step` towards the mean of
// its neighbours s_i', weighted by D_0(s_i') / D(s_i'), with D the grid's density (Eq. 1: valence over
// the spherical area of the adjacent triangles) and D_0 the mesh's, interpolated where s_i' lies on it.
// Where the grid is sparser than the mesh the weights pull vertices in, so the image spends its samples
// where the mesh has its detail. A move that would fold a grid triangle is undone.
#include "tools/gv-remesh/octahedral_grid.h"
#include "tools/gv-remesh/sphere_locator.h"

#include <Eigen/Core>

#include <vector>

namespace gv::remesh {

struct RelaxOptions {
  int iterations = 0;
  double step = 0.5;
};

// Eq. 1 at each vertex of a spherical mesh (S: #V unit directions, F: #F triangles).
std::vector<double> spherical_density(const std::vector<Eigen::Vector3d>& S, const std::vector<std::array<int, 3>>& F);

// Directions of the grid's vertices (grid.vertices()), starting from octahedral_direction and relaxed
// towards `density` (D_0 per vertex of the mesh that `locator` indexes, whose triangles are F).
std::vector<Eigen::Vector3d> relax_grid(const OctahedralGrid& grid, const SphereLocator& locator,
                                        const std::vector<std::array<int, 3>>& F, const std::vector<double>& density,
                                        const RelaxOptions& options);

} // namespace gv::remesh
