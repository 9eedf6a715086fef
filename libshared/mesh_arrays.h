#pragma once
// A mesh as the flat arrays that the Eigen-based code takes (point_mesh_distance, camera_colour):
// V, #V×3 positions, and F, #F×3 vertex indices, in the mesh's own vertex and face order.
#include "libshared/mesh.h"

#include <Eigen/Core>

namespace gv {

struct MeshArrays {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
};

inline MeshArrays mesh_arrays(const Mesh& mesh) {
  MeshArrays out;
  out.V.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.V.row(v.idx()) << p[0], p[1], p[2];
  }
  out.F.resize(static_cast<Eigen::Index>(mesh.n_faces()), 3);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) out.F(f.idx(), k++) = v.idx();
  }
  return out;
}

} // namespace gv
