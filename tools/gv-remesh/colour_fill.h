#pragma once
// Colours for the pixels of a geometry image that no camera saw, by multiresolution blending (Burt &
// Adelson 1983) on the sphere: the seen colours and their weights are reduced level by level
// (libshared/octahedral_pyramid.h) down to 3×3; going back up, each level keeps what it saw and takes
// the rest from the level below, so that a hole gets the low frequencies of its surroundings and the seen
// pixels keep their own colour.
#include <Eigen/Core>

#include <vector>

namespace gv::remesh {

// colour, seen: N·N, row-major; N = 2^k + 1 or 255. Pixels with seen = 1 keep their colour; the others
// are filled (left as they are when nothing at all was seen). Mirrored border pixels end up equal.
void fill_unseen(std::vector<Eigen::Vector3f>& colour, const std::vector<unsigned char>& seen, int N);

} // namespace gv::remesh
