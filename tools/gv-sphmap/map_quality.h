#pragma once
// What a spherical map is measured by: is it an embedding (no flipped face, signed area 4π), how evenly
// it samples the sphere (Eq. 1's density), and how much it stretches the surface (Sander et al. 2001).
#include "libshared/mesh.h"
#include "libshared/sphere_embedding.h"
#include "tools/gv-sphmap/progressive_mesh.h"

#include <vector>

namespace gv::sphmap {

struct MapQuality {
  SphereEmbedding embedding;   // folded faces and Σ signed spherical area / 4π (libshared/sphere_embedding.h)
  double density_ratio = 0;    // max D / min D over the vertices (Eq. 1)
  double density_cv = 0;       // standard deviation of D over its mean
  double l2_stretch = 0;       // L2 stretch of the map sphere → surface, scaled so that 1 is ideal
  double min_area = 0;         // the smallest spherical triangle's area (steradians)
};

// `sphere` holds #V unit vectors in the mesh's vertex order.
MapQuality map_quality(const Mesh& mesh, const std::vector<Vec3>& sphere);

} // namespace gv::sphmap
