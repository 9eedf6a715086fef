#pragma once
// The one array form of a mesh (libigl's plain matrices, the attributes beside them), in the mesh's own
// vertex and face order:
//   V  #V×3 positions
//   F  #F×3 vertex indices (rows of V), counter-clockwise seen from outside
//   N  #V×3 vertex normals
//   C  #V×3 vertex colours, RGB in [0, 1]
//   S  #V×3 the "sphere" property: the spherical embedding, a unit vector per vertex (gv-sphmap's)
//   M  #V×3 the "material" property: where the point sits on gv-synth's actor in its rest pose
// An attribute the mesh lacks has no rows. mesh_arrays and mesh_from_arrays are the one conversion to and
// from the OpenMesh Mesh (libshared/mesh.h), its named properties ("sphere", "material") included, so that
// code that takes arrays never looks a property up by name.
//
//   MeshArrays a = mesh_arrays(mesh);        // deleted elements left out, the rest renumbered
//   Mesh back = mesh_from_arrays(a);         // the same mesh, N recomputed when a.N is empty
#include "libshared/mesh.h"

#include <Eigen/Core>

namespace gv {

struct MeshArrays {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  Eigen::MatrixX3d N;
  Eigen::MatrixX3f C;
  Eigen::MatrixX3d S;
  Eigen::MatrixX3d M;
};

// V, F, N and C always (a Mesh holds normals and colours), S and M when the mesh has those properties.
// Colours are the bytes over 255.
MeshArrays mesh_arrays(const Mesh& mesh);

// The Mesh of the arrays: N as given (face normals from them) or computed when N is empty, C rounded to
// bytes when given, S and M as persistent "sphere" and "material" properties when given. A face OpenMesh
// cannot hold (a non-manifold edge or vertex, an orientation against its neighbours) leaves `refused`
// true (when given) and is left out.
Mesh mesh_from_arrays(const MeshArrays& arrays, bool* refused = nullptr);

} // namespace gv
