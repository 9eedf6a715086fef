#include "tools/gv-diff/diff.h"

#include "formats/file_kind.h"
#include "formats/geometry_image.h"
#include "formats/mesh.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "tools/gv-diff/grade.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace gv {
namespace {

const char* kind_name(FileKind kind) {
  switch (kind) {
  case FileKind::mesh: return "mesh";
  case FileKind::geometry_image: return "geometry image";
  case FileKind::geometry_video: return "geometry video";
  default: return "";
  }
}

// By the name alone, before the files are opened: a missing file still has a kind to be refused by.
FileKind kind_of(const std::string& path) {
  FileKind kind = file_kind_of_name(path);
  if (kind == FileKind::mesh || kind == FileKind::geometry_image || kind == FileKind::geometry_video) return kind;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  throw Error(path, "unsupported kind" + (ext.empty() ? std::string() : " (" + ext + ")") +
                        ": gv-diff compares .ply/.obj/.off meshes, .exr geometry images and .avi geometry videos");
}

// Before the kinds are compared, so that a missing file is reported as such rather than as not comparable.
void check_readable(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder");
  if (!std::ifstream(path, std::ios::binary)) throw Error(path, "cannot open");
}

std::string number(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string value_text(const nlohmann::ordered_json& value) {
  if (value.is_null()) return "inf"; // the only figure JSON cannot hold is an infinite PSNR
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_integer()) return std::to_string(value.get<long>());
  if (value.is_number()) return number(value.get<double>());
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  std::string text;
  for (const auto& element : value) text += (text.empty() ? "" : " ") + value_text(element);
  return text;
}

void print_lines(const nlohmann::ordered_json& figures, const std::string& prefix, bool details,
                 std::ostream& out) {
  for (const auto& [key, value] : figures.items()) {
    if (!value.is_object()) out << prefix << key << ": " << value_text(value) << "\n";
    else if (details) print_lines(value, prefix + key + ".", details, out);
  }
}

} // namespace

DiffOptions effective(const DiffOptions& options) {
  DiffOptions out = options;
  bool any = options.distance.given() || options.rms.given() || options.psnr.given() ||
             options.position.given() || options.normal.given() || options.colour.given();
  if (!any) out.distance.fail = kDefaultFail;
  return out;
}

const char* grade_name(Grade grade) {
  switch (grade) {
  case Grade::same: return "same";
  case Grade::warning: return "warning";
  case Grade::failure: return "failure";
  case Grade::not_comparable: return "not comparable";
  }
  return "";
}

DiffResult not_comparable(nlohmann::ordered_json figures, const std::string& reason) {
  DiffResult result;
  result.grade = Grade::not_comparable;
  result.figures = std::move(figures);
  result.figures["result"] = grade_name(result.grade);
  result.figures["reason"] = reason;
  return result;
}

DiffResult diff_files(const std::string& a, const std::string& b, const DiffOptions& options) {
  FileKind ka = kind_of(a), kb = kind_of(b);
  check_readable(a);
  check_readable(b);
  if (ka != kb) {
    nlohmann::ordered_json figures;
    figures["kind"] = std::string(kind_name(ka)) + " vs " + kind_name(kb);
    return not_comparable(figures, "different kinds");
  }
  switch (ka) {
  case FileKind::mesh: {
    Timer read("read");
    Mesh ma = read_mesh(a), mb = read_mesh(b);
    read.stop();
    return diff_meshes(ma, mb, options);
  }
  case FileKind::geometry_image: {
    Timer read("read");
    GeometryImage ia = read_geometry_image(a), ib = read_geometry_image(b);
    read.stop();
    return diff_geometry_images(ia, ib, options);
  }
  case FileKind::geometry_video: return diff_geometry_videos(a, b, options);
  default: break;
  }
  throw Error(a, "unsupported kind");
}

void print_result(const DiffResult& result, std::ostream& out, bool json, bool details) {
  if (json) out << result.figures.dump(2) << "\n";
  else print_lines(result.figures, "", details, out);
}

} // namespace gv
