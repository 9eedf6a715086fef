#pragma once
// --repair: what can be fixed without guessing. Keeps the component with the most faces and closes each
// hole of at most `max_hole` edges with a fan around a new vertex at the hole's centroid.
#include "libshared/mesh.h"

#include <string>

namespace gv::sphmap {

// Changes the mesh in place and says what it changed ("dropped 1 of 2 components (12 faces), closed 3
// holes"); empty when it changed nothing. Vertex order is kept for the vertices that remain.
std::string repair_mesh(Mesh& mesh, int max_hole = 64);

} // namespace gv::sphmap
