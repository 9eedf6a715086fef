#pragma once
// Sampling density on the sphere (the paper's Eq. 1) and the optimisation of Eq. 2 with D0 = 1, by the
// weighted Laplacian steps of Eq. 3, each vertex kept inside the kernel of its 1-ring so that no face ever
// flips.
#include "tools/gv-sphmap/progressive_mesh.h"

#include <vector>

namespace gv::sphmap {

// D(s_i) = N_i / Σ Area(Δ_ii') for every vertex that some face uses (0 for the others); #V long.
std::vector<double> sampling_density(const std::vector<Triangle>& faces, const std::vector<Vec3>& sphere);

struct DensityOptions {
  int sweeps = 10;         // at most this many passes over all vertices
  double epsilon = 1e-4;   // stop once no vertex moves further than this on the unit sphere
};

// Optimises the positions of the vertices the faces use; returns the number of sweeps done. The order of
// updates is fixed by a colouring of the vertices (no two neighbours share a colour, so a colour moves in
// parallel), which makes the result the same whatever the thread count.
int optimise_density(const std::vector<Triangle>& faces, std::vector<Vec3>& sphere,
                     const DensityOptions& options);

} // namespace gv::sphmap
