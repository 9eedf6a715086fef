#pragma once
// gv-export's stage as a library the tests link: a geometry video, or the clips of a motion graph, as one
// binary glTF 2.0 file (.glb) for Blender, game engines and web viewers.
//
// Today's clips give each frame a parameterization of its own, so each frame is a mesh of its own
// (frame_mesh.h) under a node of its own, and a clip's animation shows one frame node at a time: its
// scale steps (STEP interpolation) from 0 to 1 at the frame's time and back to 0 at the next frame's.
// Positions are the video's 16-bit values as they are (KHR_mesh_quantization), the clip's node turning
// them back into metres by the video's own origin and step, so nothing is lost against the video; the
// character's root node turns gv's z-up world into glTF's y-up. Normals are 8-bit; the colour of each
// frame is a PNG texture in the octahedral layout; the triangles and texture coordinates, alike for
// every frame of a level, are written once.
#include <cstddef>
#include <string>

namespace gv {

struct ExportOptions {
  std::string input;  // CLIP.avi, or GRAPH.json (every clip of the graph, transitions left out)
  std::string output; // OUT.glb
  int size = 0;       // the level of detail to write (lod_levels); 0: the clips' own size
};

struct ExportSummary {
  int clips = 0, frames = 0;
  std::size_t bytes = 0; // of the file
};

// Every video's header is read before any frame is decoded: a missing or damaged video, or one that
// holds another frame count than the graph says, throws gv::Error naming it, with nothing written. The
// file is written whole or not at all (atomic_output.h).
ExportSummary export_glb(const ExportOptions& options);

} // namespace gv
