#pragma once
// Simplification of a closed genus-0 mesh to a tetrahedron, kept as a progressive mesh (Hoppe 1996): the
// base tetrahedron and, for every edge collapse, what a vertex split needs to undo it.
#include "libshared/mesh.h"

#include <array>
#include <vector>

namespace gv::sphmap {

// The stage's vocabulary: points and sphere directions, and a face as its three vertex numbers.
using Vec3 = OpenMesh::Vec3d;
using Triangle = std::array<int, 3>;

// The inverse of one collapse of v0 into v1: v0 comes back, the two faces the collapse removed come back
// with their vertices, and the faces v0 had handed to v1 (moved_faces[first_moved, first_moved + moved))
// take v0 again in place of v1. Face numbers are the input mesh's.
struct VertexSplit {
  int v0 = -1, v1 = -1;
  std::array<int, 2> faces{-1, -1};
  std::array<Triangle, 2> triangles{};
  int first_moved = 0, moved = 0;
};

struct ProgressiveMesh {
  std::vector<int> base_faces;          // the tetrahedron's four faces, by input face number
  std::vector<Triangle> base_triangles; // and their vertices
  std::vector<VertexSplit> splits;      // in collapse order: refinement walks it backwards
  std::vector<int> moved_faces;
};

// Collapses edges by quadric error, first only where no face normal flips and no sliver appears, then
// wherever the collapse keeps the mesh a closed manifold, until four vertices are left. Throws gv::Error
// (no file) when the mesh cannot be brought down to a tetrahedron.
ProgressiveMesh simplify_to_tetrahedron(const Mesh& mesh);

} // namespace gv::sphmap
