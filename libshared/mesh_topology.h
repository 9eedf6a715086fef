#pragma once
// What gv-info reports of a mesh and what gv-sphmap checks before it maps one: counts, manifoldness,
// boundary loops, connected components, Euler characteristic and genus.
#include "libshared/mesh.h"

namespace gv {

struct MeshTopology {
  long vertices = 0, edges = 0, faces = 0;
  long boundary_loops = 0;
  long components = 0;
  long non_manifold_edges = 0;    // edges with more than two faces (found on the raw face list)
  long non_manifold_vertices = 0; // vertices whose faces form more than one fan
  long isolated_vertices = 0;
  long euler = 0;                 // V − E + F
  long genus = 0;                 // (2·C − χ − B) / 2 for a manifold mesh
  bool closed() const { return boundary_loops == 0; }
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  bool sphere_like() const { return closed() && manifold() && components == 1 && genus == 0; }
};

MeshTopology mesh_topology(const Mesh& mesh);

} // namespace gv
