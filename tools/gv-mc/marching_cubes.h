#pragma once
// Marching Cubes (Lorensen & Cline 1987) on a dense voxel grid, with a case table derived at start-up
// rather than typed in: on every cube face, corners above the iso value that touch only diagonally are
// kept apart, and both cubes that share a face decide it alike, so the surface is closed and manifold
// (no cracks, no holes) without the ambiguity tests of the classic table.
#include "libshared/mesh_arrays.h"
#include "libshared/voxel_grid.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace gv {

// Marching cubes' own output, before make_surface keeps one component and smooths it: lists that the
// layers of the grid fill in parallel, each at its own offset.
struct TriangleSoup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles; // counter-clockwise seen from outside (low values)
};

// The iso-surface value = iso of the grid, voxels outside the grid counting as 0 (so the surface is
// closed). Vertices on grid edges are shared between cubes; each lies strictly inside its edge (at
// least 1% of the edge from either end), so no triangle collapses to a point. Same output whatever the
// thread count.
TriangleSoup marching_cubes(const VoxelGrid& grid, float iso);

// The soup as a mesh's arrays: V and F, no attributes.
MeshArrays soup_arrays(const TriangleSoup& soup);

} // namespace gv
