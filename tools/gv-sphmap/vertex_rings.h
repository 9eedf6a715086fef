#pragma once
// The faces around each vertex of a triangle list, and a colouring of the vertices in which no two
// vertices of one face share a colour: the vertices of a colour can move at once, in parallel, and the
// result does not depend on the thread count.
#include "tools/gv-sphmap/progressive_mesh.h"

#include <utility>
#include <vector>

namespace gv::sphmap {

struct VertexRings {
  // The faces of vertex v are incident[offset[v], offset[v + 1]).
  std::vector<int> offset, incident;
  // Vertices grouped by colour, each group in vertex order; vertices no face uses are in none.
  std::vector<std::vector<int>> colours;
};

VertexRings vertex_rings(const std::vector<Triangle>& faces, std::size_t n_vertices);

// The two other corners of face t, in its turning order after v.
inline std::pair<int, int> opposite(const Triangle& t, int v) {
  if (t[0] == v) return {t[1], t[2]};
  if (t[1] == v) return {t[2], t[0]};
  return {t[0], t[1]};
}

} // namespace gv::sphmap
