#pragma once
// From marching cubes' triangles to the mesh the later stages want (the paper's §3.1): the largest
// connected component only, smoothed without shrinking, with outward normals.
#include "libshared/mesh.h"
#include "tools/gv-mc/marching_cubes.h"

namespace gv {

struct SurfaceOptions {
  int smoothing = 10;     // Taubin iterations (each a shrink and an inflate step); 0: none
  double lambda = 0.5;    // Taubin's positive factor
  double mu = -0.53;      // Taubin's negative factor, |mu| > lambda so that the volume is kept
};

struct SurfaceReport {
  long components = 0;       // in the marching-cubes output
  long dropped_faces = 0;    // faces of the components left out
};

// The largest component (by face count) of the soup as a Mesh, Taubin-smoothed (Taubin 1995: a Laplacian
// step λ followed by an inflating step μ, which removes the voxel staircase but not the volume), with
// area-weighted vertex normals.
Mesh make_surface(const TriangleSoup& soup, const SurfaceOptions& options, SurfaceReport* report = nullptr);

} // namespace gv
