#pragma once
// gv-diff's comparisons, graded like OpenImageIO's idiff: a difference beyond a --warn threshold is a
// warning, beyond a --fail threshold a failure, and files that cannot be set side by side (different
// kinds, sizes or frame counts) are "not comparable". The figures are a flat JSON object (nested objects
// for the details) that the tool prints as `key: value` lines or, with --json, as it is.
#include "formats/geometry_image.h"
#include "libshared/mesh.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>

namespace gv {

// A pair of thresholds on one figure; an empty one is not checked.
struct Limit {
  std::optional<double> fail, warn;
  bool given() const { return fail || warn; }
};

struct DiffOptions {
  // Meshes: the symmetric Hausdorff distance (metres), and the per-vertex "sphere"/"material"
  // differences where both meshes have them. Geometry images and videos: every channel group's maximum
  // absolute difference, unless the group's own limit below is given.
  Limit distance;
  Limit rms; // the symmetric RMS surface distance (meshes), the RMS of P (images)
  Limit psnr;  // dB, lower is worse: position PSNR (meshes, images), position and colour PSNR (videos)
  Limit position, normal, colour; // --fail-P, --fail-N, --fail-RGB and their warnings
  long samples = -1; // points sampled on each mesh's faces besides its vertices; −1: one per face
};

// Without any threshold on the command line, any difference beyond this fails (idiff's default).
inline constexpr double kDefaultFail = 1e-6;

// The exit statuses of gv-diff; 1 (unreadable file) and 2 (usage) come from gv::Cli.
enum class Grade { same = 0, warning = 3, failure = 4, not_comparable = 5 };

struct DiffResult {
  Grade grade = Grade::same;
  nlohmann::ordered_json figures = nlohmann::ordered_json::object();
};

// Compares two files of the same kind, chosen by extension: .ply/.obj/.off meshes, .exr geometry images,
// .avi geometry videos. Throws gv::Error for a file that cannot be read or is of no kind gv-diff knows.
DiffResult diff_files(const std::string& a, const std::string& b, const DiffOptions& options);

// The comparisons themselves, for tests that build their inputs in memory. `a` is the reference: its
// bounding-box diagonal is the scale of the percentages and the PSNR peak.
DiffResult diff_meshes(const Mesh& a, const Mesh& b, const DiffOptions& options);
DiffResult diff_geometry_images(const GeometryImage& a, const GeometryImage& b, const DiffOptions& options);
// Videos are streamed frame by frame from their files, so a long clip needs two frames of memory.
DiffResult diff_geometry_videos(const std::string& a, const std::string& b, const DiffOptions& options);

// `key: value` lines, an infinite PSNR as "inf", the nested details (as a.b: value) only with `details`;
// or, with `json`, the whole JSON object.
void print_result(const DiffResult& result, std::ostream& out, bool json, bool details);

} // namespace gv
