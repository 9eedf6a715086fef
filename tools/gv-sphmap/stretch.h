#pragma once
// Stretch optimisation on the sphere (Praun & Hoppe 2003, after Sander et al. 2001): each vertex moves to
// lower the L2 stretch of its 1-ring, Σ A(Δ) (Γ² + γ²) / 2 over the faces, where Γ, γ are the singular
// values of the affine map from the spherical triangle's chord triangle to the surface triangle and A(Δ)
// is the surface triangle's area, or its L4 counterpart Σ A(Δ) ((Γ² + γ²) / 2)². The energy grows without
// bound as a spherical triangle shrinks, so it gives every part of the surface room on the sphere in
// proportion to its area; every move is also kept inside the vertex's kernel, so no face flips.
#include "tools/gv-sphmap/progressive_mesh.h"

#include <vector>

namespace gv::sphmap {

struct StretchOptions {
  int sweeps = 5;         // at most this many passes over all vertices
  double epsilon = 1e-4;  // stop once no vertex moves further than this fraction of its ring's size
  // Each face stands for its own surface triangle: the energy is then the map's stretch itself, for the
  // full-resolution mesh. Otherwise it stands for the area its vertices carry (a coarse level).
  bool own_area = false;
  // 2: the L2 stretch. 4: the L4 norm, which weighs the most stretched faces more: those are where a
  // geometry image's samples lie far apart and its surface cuts across the folds between limbs and body.
  int norm = 2;
  // Length that turns the change of the surface normal across a face into stretch (Sander et al. 2002's
  // signal-specialised metric, the signal being the surface and its normal): each target edge's squared
  // length gains normal_length² |n_j − n_k|², so curved faces, which a geometry image's flat cells cut
  // across, get more room on the sphere. 0: the geometric stretch alone.
  double normal_length = 0;
};

// Optimises the positions on the sphere of the vertices the faces use, against the surface positions
// `points` (#V, the mesh's) and the surface area each vertex stands for (#V; at full resolution a third
// of its faces' areas, at a coarse level also that of the vertices collapsed into it), which each vertex
// shares out evenly among its faces, and the unit surface normals (#V; read only when
// options.normal_length > 0); returns the number of sweeps done. Vertices move colour by colour of a vertex
// colouring, so the result is the same whatever the thread count.
int optimise_stretch(const std::vector<Triangle>& faces, const std::vector<Vec3>& points,
                     const std::vector<double>& vertex_area, const std::vector<Vec3>& normals,
                     std::vector<Vec3>& sphere, const StretchOptions& options);

} // namespace gv::sphmap
