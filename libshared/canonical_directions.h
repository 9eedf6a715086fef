#pragma once
// The canonical direction of every vertex of the M×M octahedral grid (M = 2^k + 1, vertices as
// octahedral_grid(M) numbers them): the unit octahedron 1-to-4 subdivided k − 1 times with new vertices
// at the normalised edge midpoints (the paper's §3.3). The levels nest: the vertex at pixel (r, c) of the
// (2^l + 1)² grid is the one at (r·2^(k−l), c·2^(k−l)) of the M×M grid, with the same direction; triangle
// areas vary by about 2.1 at 257² (the plain normalised flat octahedron: about 5.2).
#include <Eigen/Core>

#include <vector>

namespace gv {

std::vector<Eigen::Vector3d> canonical_directions(int M);

} // namespace gv
