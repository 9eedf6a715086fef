#pragma once
// The mesh targets (ply, obj, off) differ only in the extension that picks the reader.
#include "formats/mesh.h"
#include "tests/fuzz/fuzz.h"

namespace gv::fuzz {

// read_mesh, as the tools call it: the file's own parser, then OpenMesh building the faces.
inline void read_mesh_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = write(name, data, size);
  read_or_refuse([&] { gv::read_mesh(path); });
}

} // namespace gv::fuzz
