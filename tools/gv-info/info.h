#pragma once
// gv-info's stage: what a gv file holds, as an ordered JSON object (the same keys for text and --json).
#include <nlohmann/json.hpp>

#include <string>

namespace gv {

// Describes one file, choosing its kind by content (magic bytes) and then by extension: a rig
// (cameras.yaml), a mesh (PLY, OBJ, OFF), a volume (VDB), a geometry image (EXR), a geometry video
// (AVI) or a motion graph (JSON). Throws gv::Error(path, reason) for a file it cannot describe.
nlohmann::ordered_json describe_file(const std::string& path);

// The text form: "PATH:" then one "  key: value" per line; nested objects give dotted keys, arrays of
// numbers are space-separated.
std::string info_text(const std::string& path, const nlohmann::ordered_json& description);

} // namespace gv
