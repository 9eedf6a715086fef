#pragma once
// Whether a map of a closed triangle mesh onto the unit sphere is an embedding (one-to-one): every
// spherical triangle positively oriented (spherical_orientation.h, the robust determinant, so that the
// slivers of a marching-cubes mesh are judged by their shape and not by rounding) and the signed areas
// summing to 4π, once round the sphere. gv-sphmap certifies its maps with it and gv-remesh checks the
// maps it reads with it, so that the two never disagree.
//
//   SphereEmbedding e = sphere_embedding(S, F); // S: #V unit vectors, F: #F triangles (rows of S)
//   if (!e.embedding()) throw Error(path, "the map " + e.problem());
#include <array>
#include <string>
#include <vector>

namespace gv {

struct SphereEmbedding {
  long faces = 0;
  long folded = 0;        // faces whose spherical orientation is not positive: folded or degenerate
  double coverage = 0;    // Σ signed spherical area / 4π: 1 for an embedding
  bool embedding() const; // faces > 0, folded = 0, coverage 1 within 1e-3
  // Why it is not an embedding, as the end of a sentence about the map ("is not an embedding: 4 of 128
  // triangles folded or degenerate", "covers the sphere 2.000000 times, not once"); empty when it is.
  std::string problem() const;
};

// Vec3: OpenMesh::Vec3d or Eigen::Vector3d.
template <class Vec3>
SphereEmbedding sphere_embedding(const std::vector<Vec3>& sphere, const std::vector<std::array<int, 3>>& faces);

} // namespace gv
