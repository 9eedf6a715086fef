#pragma once
// Meshes on disk: binary little-endian PLY with vertex normals (nx ny nz) and colours (red green blue,
// uchar), provenance in a comment, and the extra vertex properties of libshared/mesh.h as double scalars:
// "sphere" as sx sy sz, "material" as mx my mz. MeshLab and Blender open such files (they ignore what
// they do not know). OBJ and OFF are read too (the test meshes in ../shared/data).
#include "libshared/mesh.h"
#include "libshared/mesh_arrays.h"

#include <string>

namespace gv {

struct MeshContents {
  bool normals = false, colours = false, sphere = false, material = false;
};

// Which of the attributes N, C, S, M the arrays hold (a file's, from read_raw_mesh).
MeshContents mesh_contents(const MeshArrays& mesh);

// A mesh file as it is, before OpenMesh sees it: V, F (polygons are split into fans), and N, C, S, M as
// the file holds them (no rows when it lacks them). gv-info describes this, so that it can report what a
// Mesh cannot hold (edges with more than two faces). Reads and checks the file: a missing, empty or
// truncated file, another format, a header that does not parse, a face that indexes past the vertices or
// repeats one, a NaN or infinite position each throw gv::Error(path, reason).
MeshArrays read_raw_mesh(const std::string& path);

// Reads a mesh. Checks as read_raw_mesh does, and also that OpenMesh can hold every face: a non-manifold
// edge or vertex, or faces oriented against each other, throw gv::Error(path, reason) naming how many.
// Properties the file holds are attached under the names above; normals are computed when the file has
// none. `contents` (optional) says which were present.
Mesh read_mesh(const std::string& path, MeshContents* contents = nullptr);

// Writes binary PLY atomically: normals always, colours when `colours`, and the "sphere"/"material"
// properties when the mesh has them. Byte-stable for the same mesh. OpenMesh leaves the normals of new
// vertices uninitialised, so call update_normals() after building a mesh; normals that are visibly not
// unit vectors (zero, NaN) are recomputed here.
void write_mesh(const Mesh& mesh, const std::string& path, bool colours = true);

// The same from the arrays, S and M when they have rows; colours (when `colours`) need C.
void write_mesh(const MeshArrays& mesh, const std::string& path, bool colours = true);

} // namespace gv
