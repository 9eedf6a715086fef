#pragma once
// A mesh as the flat arrays that the Eigen-based code takes (point_mesh_distance, camera_colour):
// V, #V×3 positions, F, #F×3 vertex indices, and N, #V×3 the vertex normals as the mesh holds them
// (mesh_arrays fills it; arrays read from a file for V and F alone leave it empty), in the mesh's own
// vertex and face order.
#include "libshared/mesh.h"

#include <Eigen/Core>

namespace gv {

struct MeshArrays {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  Eigen::MatrixX3d N;
};

inline MeshArrays mesh_arrays(const Mesh& mesh) {
  MeshArrays out;
  out.V.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  out.N.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.V.row(v.idx()) << p[0], p[1], p[2];
    const auto& n = mesh.normal(v);
    out.N.row(v.idx()) << n[0], n[1], n[2];
  }
  out.F.resize(static_cast<Eigen::Index>(mesh.n_faces()), 3);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) out.F(f.idx(), k++) = v.idx();
  }
  return out;
}

} // namespace gv
