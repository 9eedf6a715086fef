#include "tools/gv-video/clip.h"

#include "formats/geometry_image.h"
#include "formats/geometry_video.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/progress.h"
#include "libshared/stats.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>
#include <sstream>

namespace gv {
namespace {

std::string size_text(int N) { return std::to_string(N) + "×" + std::to_string(N); }

} // namespace

void encode_clip(const EncodeOptions& o) {
  if (o.frames.empty()) throw UsageError("no frames to encode");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  int size = 0, level = -1, bad = 0;
  bool colour = false;
  std::string units, first;
  {
    Timer timer("scan");
    for (const auto& path : o.frames) {
      try {
        GeometryImage image = read_geometry_image(path);
        if (first.empty()) {
          first = path;
          size = image.size;
          level = image.level();
          units = image.units;
        } else if (image.size != size) {
          throw Error(path, size_text(image.size) + ", but " + first + " is " + size_text(size));
        }
        colour = colour || !image.colour.empty();
        for (const auto& p : image.position) {
          lo = lo.cwiseMin(p.cast<double>());
          hi = hi.cwiseMax(p.cast<double>());
        }
      } catch (const Error& e) {
        // Every bad frame is named before the tool fails.
        std::cerr << tool_name() << ": " << e.what() << "\n";
        ++bad;
      }
    }
  }
  if (bad) throw Error("", std::to_string(bad) + " of " + std::to_string(o.frames.size()) + " frames cannot be encoded");

  GeometryVideoHeader header = geometry_video_quantisation(lo, hi, o.paper, o.output);
  header.size = size;
  header.level = level;
  header.fps = o.fps;
  header.frames = static_cast<int>(o.frames.size());
  header.units = units;
  header.colour = colour;
  std::ostringstream steps;
  steps << o.output << ": " << header.frames << " frames " << size_text(size) << ", " << header.bits
        << " bits, step " << header.step.x() * 1000 << " / " << header.step.y() * 1000 << " / "
        << header.step.z() * 1000 << " mm";
  note(steps.str());

  Timer timer("encode");
  GeometryVideoWriter writer(o.output, header);
  Progress progress("encode", o.frames.size());
  for (const auto& path : o.frames) {
    GeometryImage image = read_geometry_image(path);
    writer.add(image, path);
    progress.step();
  }
  writer.finish();
  timer.stop();
  stats()["frames"] = header.frames;
  stats()["size"] = size;
  stats()["bits"] = header.bits;
  stats()["step_mm"] = {header.step.x() * 1000, header.step.y() * 1000, header.step.z() * 1000};
  stats()["bytes"] = std::filesystem::file_size(o.output);
}

void check_frame_pattern(const std::string& pattern) {
  // One %d, %Nd or %0Nd and no other conversion ("%%" is a literal percent sign).
  static const std::regex one(R"(^([^%]|%%)*%0?[0-9]{0,2}d([^%]|%%)*$)");
  if (!std::regex_match(pattern, one))
    throw UsageError("-o " + pattern + ": the pattern needs exactly one %d, e.g. DIR/%04d.exr");
  if (std::filesystem::path(pattern).extension() != ".exr")
    throw UsageError("-o " + pattern + ": geometry images are .exr files");
}

std::string frame_path(const std::string& pattern, int number) {
  int length = std::snprintf(nullptr, 0, pattern.c_str(), number);
  std::string path(static_cast<std::size_t>(length) + 1, '\0');
  std::snprintf(path.data(), path.size(), pattern.c_str(), number);
  path.resize(static_cast<std::size_t>(length));
  return path;
}

int decode_clip(const DecodeOptions& o) {
  check_frame_pattern(o.pattern);
  std::vector<std::string> written;
  try {
    Timer timer("decode");
    GeometryVideoReader reader(o.input);
    Progress progress("decode", static_cast<std::size_t>(reader.header().frames));
    GeometryImage image;
    while (reader.read(image)) {
      std::string path = frame_path(o.pattern, o.start_number + static_cast<int>(written.size()));
      write_geometry_image(image, path);
      written.push_back(path);
      progress.step();
    }
  } catch (...) {
    std::error_code ec;
    for (const auto& path : written) std::filesystem::remove(path, ec);
    throw;
  }
  stats()["frames"] = written.size();
  return static_cast<int>(written.size());
}

} // namespace gv
