#pragma once
// What kind of gv file a file is: by its first bytes (the formats' magic numbers), or by its name's
// extension where the bytes say nothing (OBJ, OFF, JSON have no magic). One sniffer for every tool:
// gv-info picks a reader with it, gv-diff a comparison, the readers a better refusal than "not a PLY
// file": " (it is a PNG image)".
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <string_view>

namespace gv {

enum class FileKind { unknown, rig, mesh, volume, geometry_image, geometry_video, motion_graph, png, riff };

// The kind that `first_bytes` (as many as the caller has; 12 tell every kind apart) start with: a PLY
// header line, OpenVDB's 8-byte magic, OpenEXR's, an AVI (RIFF with "AVI " at byte 8; riff for any other
// RIFF file), YAML's directive, PNG's signature; unknown otherwise.
inline FileKind file_kind(std::string_view first_bytes) {
  auto starts = [&](std::string_view magic) { return first_bytes.substr(0, magic.size()) == magic; };
  using namespace std::string_view_literals;
  if (starts("ply\n") || starts("ply\r\n")) return FileKind::mesh;
  if (starts("\x20\x42\x44\x56\0\0\0\0"sv)) return FileKind::volume;
  if (starts("\x76\x2f\x31\x01")) return FileKind::geometry_image;
  if (starts("RIFF"))
    return first_bytes.size() >= 12 && first_bytes.substr(8, 4) == "AVI " ? FileKind::geometry_video : FileKind::riff;
  if (starts("%YAML")) return FileKind::rig;
  if (starts("\x89PNG")) return FileKind::png;
  return FileKind::unknown;
}

// The kind a file's extension names, in any case: .ply .obj .off, .yaml .yml, .json, .vdb, .exr, .avi.
inline FileKind file_kind_of_name(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply" || ext == ".obj" || ext == ".off") return FileKind::mesh;
  if (ext == ".yaml" || ext == ".yml") return FileKind::rig;
  if (ext == ".json") return FileKind::motion_graph;
  if (ext == ".vdb") return FileKind::volume;
  if (ext == ".exr") return FileKind::geometry_image;
  if (ext == ".avi") return FileKind::geometry_video;
  return FileKind::unknown;
}

// What a refusal adds about the bytes it was given: " (it is a PNG image)", or "" when they are none of
// the formats gv meets.
inline std::string file_kind_note(std::string_view first_bytes) {
  switch (file_kind(first_bytes)) {
  case FileKind::png: return " (it is a PNG image)";
  case FileKind::geometry_image: return " (it is an OpenEXR image)";
  case FileKind::geometry_video:
  case FileKind::riff: return " (it is a RIFF/AVI file)";
  case FileKind::volume: return " (it is an OpenVDB volume)";
  case FileKind::mesh: return " (it is a PLY file)";
  case FileKind::rig: return " (it is a YAML file)";
  case FileKind::motion_graph:
  case FileKind::unknown: break;
  }
  return "";
}

} // namespace gv
