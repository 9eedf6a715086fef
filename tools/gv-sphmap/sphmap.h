#pragma once
// gv-sphmap's stage (the paper's §3.2 after Praun & Hoppe 2003): a bijective map of a closed genus-0
// mesh onto the unit sphere with a uniform vertex sampling density. Simplify to a tetrahedron, put the
// tetrahedron on the sphere, undo the collapses one vertex split at a time with each new vertex inside
// the spherical kernel of its 1-ring, and optimise the stretch (stretch.h) every time the mesh has grown
// by `growth` and once more at full resolution (there in the L2 or the L4 norm); optionally end with
// sweeps of the density energy (Eq. 2, D0 = 1).
#include "libshared/mesh.h"
#include "libshared/mesh_topology.h"
#include "tools/gv-sphmap/progressive_mesh.h"

#include <string>
#include <vector>

namespace gv::sphmap {

struct SphmapOptions {
  double growth = 1.5;     // optimise the stretch whenever the vertex count has grown by this factor
  int level_sweeps = 5;    // stretch sweeps at each of those levels
  int final_sweeps = 20;   // and at full resolution
  int final_norm = 4;      // of the stretch at full resolution: 2 (L2) or 4 (L4), see stretch.h
  // The stretch's normal term (stretch.h, normal_length) as a fraction of the square root of the surface's
  // area, at every level; 0 leaves the geometric stretch alone. 0.1 puts a geometry image's samples where
  // the surface bends: 4-5 dB closer to the person mesh at 255², 2 dB to the bunny at 257².
  double normal_weight = 0.1;
  int density_sweeps = 0;  // then sweeps of the density energy (Eq. 2, D0 = 1)
  double epsilon = 1e-4;   // a sweep in which no vertex moves further than this ends the optimisation
};

// Empty when the mesh can be mapped, else why not, with the numbers: "genus 2", "3 boundary loops",
// "2 components", "4 non-manifold edges".
std::string topology_problem(const MeshTopology& topology);

// #V unit vectors, one per vertex of a closed, manifold, genus-0 mesh (see topology_problem). Throws
// gv::Error (no file) when the mesh defeats it.
std::vector<Vec3> spherical_map(const Mesh& mesh, const SphmapOptions& options = {});

} // namespace gv::sphmap
