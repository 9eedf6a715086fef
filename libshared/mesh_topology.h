#pragma once
// What gv-info reports of a mesh and what gv-sphmap checks before it maps one: counts, manifoldness,
// boundary loops, connected components, Euler characteristic and genus.
#include "libshared/mesh.h"
#include "libshared/mesh_arrays.h"

namespace gv {

struct MeshTopology {
  long vertices = 0, edges = 0, faces = 0;
  long boundary_loops = 0;
  long components = 0;            // connected pieces of surface (isolated vertices are not counted)
  long non_manifold_edges = 0;    // edges with more than two faces (found on the raw face list)
  long non_manifold_vertices = 0; // vertices whose faces form more than one fan
  long isolated_vertices = 0;     // vertices on no face; left out of euler and genus
  long euler = 0;                 // V − E + F, V without the isolated vertices
  long genus = 0;                 // (2·C − χ − B) / 2 for a manifold mesh
  bool closed() const { return boundary_loops == 0; }
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  bool sphere_like() const { return closed() && manifold() && components == 1 && genus == 0; }
};

// The topology of an OpenMesh mesh (deleted elements left out). Such a mesh cannot hold an edge with
// more than two faces, so non_manifold_edges is 0 here; the overload below finds them.
MeshTopology mesh_topology(const Mesh& mesh);
// The same on the arrays (V and F only), as a file holds them: edges with more than two faces are found.
MeshTopology mesh_topology(const MeshArrays& mesh);

} // namespace gv
