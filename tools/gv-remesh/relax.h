#pragma once
// The regular subdivided octahedron relaxed towards the spherical mesh's sampling density (the paper's
// Eq. 3, after Zhou et al. 2004): each iteration moves every grid vertex s_i by `step` towards the mean of
// its neighbours s_i', weighted by D_0(s_i') / D(s_i'), with D the grid's density (Eq. 1: valence over
// the spherical area of the adjacent triangles) and D_0 the mesh's, interpolated where s_i' lies on it.
// Where the grid is sparser than the mesh the weights pull vertices in, so the image spends its samples
// where the mesh has its detail. A move that would fold a grid triangle is undone.
//
// A Laplacian step moves density by about one ring, so the fine grid alone would need thousands of
// iterations to carry samples from the body into a limb. The relaxation therefore runs coarse to fine
// (Zhou et al.'s multiresolution schedule): the octahedron's 5×5 grid is relaxed, 1-to-4 subdivided at
// its edge midpoints, relaxed again, and so on up to the image's grid.
#include "libshared/octahedral_grid.h"
#include "libshared/sphere_locator.h"

#include <Eigen/Core>

#include <vector>

namespace gv::remesh {

struct RelaxOptions {
  int iterations = 0; // per level of the coarse-to-fine schedule
  double step = 0.5;
};

// Eq. 1 at each vertex of a spherical mesh (S: #V unit directions, F: #F triangles).
std::vector<double> spherical_density(const std::vector<Eigen::Vector3d>& S, const std::vector<std::array<int, 3>>& F);

// `iterations` of Eq. 3 on the grid's vertices, from `start` (one direction per grid vertex), towards
// `density` (D_0 per vertex of the mesh that `locator` indexes, whose triangles are F).
std::vector<Eigen::Vector3d> relax_grid(const OctahedralGrid& grid, std::vector<Eigen::Vector3d> start,
                                        const SphereLocator& locator, const std::vector<std::array<int, 3>>& F,
                                        const std::vector<double>& density, const RelaxOptions& options);

// The directions of the regular grid (octahedral_direction at each vertex's pixel).
std::vector<Eigen::Vector3d> regular_directions(const OctahedralGrid& grid);

// The grid of size N (2^k + 1) relaxed coarse to fine: `options.iterations` at every level from 5×5 up.
std::vector<Eigen::Vector3d> relax_coarse_to_fine(const OctahedralGrid& grid, const SphereLocator& locator,
                                                  const std::vector<std::array<int, 3>>& F,
                                                  const std::vector<double>& density, const RelaxOptions& options);

} // namespace gv::remesh
