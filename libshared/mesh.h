#pragma once
// The triangle mesh every stage passes around: OpenMesh's array kernel with double positions, vertex
// normals and colours, and status bits so that OpenMesh's decimater and garbage collection work.
// Per-vertex extras travel as named OpenMesh properties (formats/mesh.h gives their PLY names;
// libshared/mesh_arrays.h converts them to and from the one array form, S and M):
//   "sphere"   OpenMesh::Vec3d  the spherical embedding (a unit vector per vertex), from gv-sphmap
//   "material" OpenMesh::Vec3d  where the point sits on gv-synth's actor in its rest pose (ground truth)
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace gv {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using Color = OpenMesh::Vec3uc;
  VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Color | OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge | OpenMesh::Attributes::Status);
};

using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

inline constexpr const char* kSphereProperty = "sphere";
inline constexpr const char* kMaterialProperty = "material";

} // namespace gv
