#pragma once
// Meshes on disk: binary little-endian PLY through OpenMesh, with vertex normals (nx ny nz) and colours
// (red green blue, uchar), provenance in a comment, and the extra vertex properties of libshared/mesh.h
// as double scalars: "sphere" as sx sy sz, "material" as mx my mz. MeshLab and Blender open such files
// (they ignore what they do not know). OBJ and OFF are read too (the test meshes in ../shared/data).
#include "libshared/mesh.h"

#include <string>

namespace gv {

struct MeshContents {
  bool normals = false, colours = false, sphere = false, material = false;
};

// Reads a mesh. Checks before OpenMesh sees the file (a missing, empty or truncated file, another format,
// a face that indexes past the vertices, a NaN position) and throws gv::Error(path, reason). Properties
// the file holds are attached under the names above; `contents` (optional) says which were present.
Mesh read_mesh(const std::string& path, MeshContents* contents = nullptr);

// Writes binary PLY atomically: normals always (computed if the mesh has none), colours when `colours`,
// and the "sphere"/"material" properties when the mesh has them. Byte-stable for the same mesh.
void write_mesh(const Mesh& mesh, const std::string& path, bool colours = true);

} // namespace gv
