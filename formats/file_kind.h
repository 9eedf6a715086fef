#pragma once
// What a file's first bytes say it is, for a refusal better than "not a PLY file": " (it is a PNG
// image)", or "" when the bytes are not one of the formats gv meets.
#include <string>
#include <string_view>

namespace gv {

inline std::string file_kind(std::string_view first_bytes) {
  auto starts = [&](std::string_view magic) { return first_bytes.substr(0, magic.size()) == magic; };
  if (starts("\x89PNG")) return " (it is a PNG image)";
  if (starts("\x76\x2f\x31\x01")) return " (it is an OpenEXR image)";
  if (starts("RIFF")) return " (it is a RIFF/AVI file)";
  if (starts(std::string_view("\x20\x42\x44\x56", 4))) return " (it is an OpenVDB volume)";
  if (starts("ply")) return " (it is a PLY file)";
  if (starts("%YAML")) return " (it is a YAML file)";
  return "";
}

} // namespace gv
