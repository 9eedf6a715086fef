#pragma once
// The 1-to-4 subdivision of directions given on the vertices of an octahedral grid onto the grid of twice
// its resolution (fine.N = 2·coarse.N − 1): even pixels keep the coarse vertex, the others take the
// normalised midpoint of the coarse edge (of the file's triangulation) they split. Applied to the regular
// octahedron it builds the canonical subdivision (canonical_directions.h); applied to a deformed grid it
// carries a coarse level's result onto the next level, exactly as the canonical levels nest.
#include "libshared/octahedral_grid.h"

#include <Eigen/Core>

#include <vector>

namespace gv {

std::vector<Eigen::Vector3d> octahedral_subdivide(const OctahedralGrid& coarse, const std::vector<Eigen::Vector3d>& directions,
                                                  const OctahedralGrid& fine);

} // namespace gv
