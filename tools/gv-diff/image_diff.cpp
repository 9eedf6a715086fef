// Geometry images and videos are compared pixel by pixel: the layout is fixed, so pixel i of one is
// pixel i of the other. Positions are judged both per channel (the thresholds) and per pixel as points
// (the RMS and the PSNR, the distance between the two surfaces' samples).
#include "formats/geometry_video.h"
#include "libshared/error.h"
#include "tools/gv-diff/grade.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace gv {
namespace {

// Per-channel maximum absolute difference and sums of squares, summed in pixel order.
struct Channels {
  std::array<double, 3> max{}, sum2{};
  long pixels = 0;

  // The callers have checked that both have the channels; a reader that returned fewer values for one
  // would be compared on the common ones rather than read past its end.
  void add(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        double d = std::abs(static_cast<double>(a[i][k]) - static_cast<double>(b[i][k]));
        max[static_cast<std::size_t>(k)] = std::max(max[static_cast<std::size_t>(k)], std::isnan(d) ? INFINITY : d);
        sum2[static_cast<std::size_t>(k)] += d * d;
      }
    pixels += static_cast<long>(n);
  }
  double group_max() const { return *std::max_element(max.begin(), max.end()); }
  // The RMS length of the per-pixel difference vector.
  double group_rms() const { return pixels ? std::sqrt((sum2[0] + sum2[1] + sum2[2]) / pixels) : 0; }
  // The RMS over every channel value, the usual measure for colours.
  double value_rms() const { return pixels ? std::sqrt((sum2[0] + sum2[1] + sum2[2]) / (3.0 * pixels)) : 0; }
};

double psnr(double peak, double rms) {
  return rms > 0 ? 20 * std::log10(peak / rms) : std::numeric_limits<double>::infinity();
}

const Limit& group_limit(const Limit& group, const DiffOptions& options) {
  return group.given() ? group : options.distance;
}

void add_channels(nlohmann::ordered_json& details, const char* group, const char* const names[3], const Channels& c) {
  for (std::size_t k = 0; k < 3; ++k)
    details[std::string(group) + names[k]] = {{"max", c.max[k]},
                                              {"rms", c.pixels ? std::sqrt(c.sum2[k] / c.pixels) : 0}};
}

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  void add(const std::vector<Eigen::Vector3f>& points) {
    for (const auto& p : points) {
      lo = lo.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
    }
  }
  double diagonal() const { return (hi - lo).allFinite() ? (hi - lo).norm() : 0; }
};

} // namespace

DiffResult diff_geometry_images(const GeometryImage& a, const GeometryImage& b, const DiffOptions& given) {
  const DiffOptions options = effective(given);
  nlohmann::ordered_json figures;
  figures["kind"] = "geometry image";
  if (a.size != b.size) {
    figures["size"] = {a.size, b.size};
    return not_comparable(figures, "different sizes");
  }
  figures["size"] = a.size;
  if (a.normal.empty() != b.normal.empty()) return not_comparable(figures, "only one has normals");
  if (a.colour.empty() != b.colour.empty()) return not_comparable(figures, "only one has colours");

  DiffResult result;
  Grader grader(result.grade);
  Channels P, N, RGB;
  P.add(a.position, b.position);
  N.add(a.normal, b.normal);
  RGB.add(a.colour, b.colour);
  Box box;
  box.add(a.position);
  figures["diagonal"] = box.diagonal();
  figures["P_max"] = P.group_max();
  figures["P_rms"] = P.group_rms();
  figures["P_psnr"] = psnr(box.diagonal(), P.group_rms());
  grader.at_most(P.group_max(), group_limit(options.position, options));
  grader.at_most(P.group_rms(), options.rms);
  grader.at_least(psnr(box.diagonal(), P.group_rms()), options.psnr);
  if (!a.normal.empty()) {
    figures["N_max"] = N.group_max();
    figures["N_rms"] = N.group_rms();
    grader.at_most(N.group_max(), group_limit(options.normal, options));
  }
  if (!a.colour.empty()) {
    figures["RGB_max"] = RGB.group_max();
    figures["RGB_rms"] = RGB.value_rms();
    grader.at_most(RGB.group_max(), group_limit(options.colour, options));
  }
  static const char* const xyz[3] = {".X", ".Y", ".Z"};
  static const char* const rgb[3] = {"R", "G", "B"};
  nlohmann::ordered_json channels;
  add_channels(channels, "P", xyz, P);
  if (!a.normal.empty()) add_channels(channels, "N", xyz, N);
  if (!a.colour.empty()) add_channels(channels, "", rgb, RGB);
  figures["channels"] = channels;
  figures["result"] = grade_name(result.grade);
  result.figures = std::move(figures);
  return result;
}

DiffResult diff_geometry_videos(const std::string& path_a, const std::string& path_b, const DiffOptions& given) {
  const DiffOptions options = effective(given);
  GeometryVideoReader a(path_a), b(path_b);
  const auto &ha = a.header(), &hb = b.header();
  nlohmann::ordered_json figures;
  figures["kind"] = "geometry video";
  if (ha.size != hb.size) {
    figures["size"] = {ha.size, hb.size};
    return not_comparable(figures, "different sizes");
  }
  if (ha.frames != hb.frames) {
    figures["frames"] = {ha.frames, hb.frames};
    return not_comparable(figures, "different frame counts");
  }
  if (ha.colour != hb.colour) return not_comparable(figures, "only one has colours");
  figures["size"] = ha.size;
  figures["frames"] = ha.frames;

  // The PSNR's peak is the whole clip's diagonal, known only after the last frame: keep each frame's RMS.
  std::vector<double> position_rms, colour_rms;
  Channels P, RGB;
  Box box;
  GeometryImage fa, fb;
  for (int frame = 0; frame < ha.frames; ++frame) {
    bool more_a = a.read(fa), more_b = b.read(fb);
    if (!more_a || !more_b) throw Error(more_a ? path_b : path_a, "ends at frame " + std::to_string(frame) +
                                                                  " of " + std::to_string(ha.frames));
    Channels p, rgb;
    p.add(fa.position, fb.position);
    rgb.add(fa.colour, fb.colour);
    P.add(fa.position, fb.position);
    RGB.add(fa.colour, fb.colour);
    box.add(fa.position);
    position_rms.push_back(p.group_rms());
    colour_rms.push_back(rgb.value_rms());
  }
  auto frame_psnr = [&](const std::vector<double>& rms, double peak) {
    std::vector<double> db;
    for (double r : rms) db.push_back(psnr(peak, r));
    return db;
  };
  std::vector<double> position_db = frame_psnr(position_rms, box.diagonal());
  std::vector<double> colour_db = frame_psnr(colour_rms, 1.0);
  auto worst = [](const std::vector<double>& db) {
    return static_cast<long>(std::min_element(db.begin(), db.end()) - db.begin());
  };

  DiffResult result;
  Grader grader(result.grade);
  figures["diagonal"] = box.diagonal();
  if (!position_db.empty()) {
    long w = worst(position_db);
    figures["psnr"] = position_db[static_cast<std::size_t>(w)];
    figures["psnr_frame"] = w;
    grader.at_least(position_db[static_cast<std::size_t>(w)], options.psnr);
  }
  figures["P_max"] = P.group_max();
  grader.at_most(P.group_max(), group_limit(options.position, options));
  if (ha.colour && !colour_db.empty()) {
    long w = worst(colour_db);
    figures["colour_psnr"] = colour_db[static_cast<std::size_t>(w)];
    figures["colour_psnr_frame"] = w;
    grader.at_least(colour_db[static_cast<std::size_t>(w)], options.psnr);
    figures["RGB_max"] = RGB.group_max();
    grader.at_most(RGB.group_max(), group_limit(options.colour, options));
  }
  figures["per_frame"] = {{"psnr", position_db}};
  if (ha.colour) figures["per_frame"]["colour_psnr"] = colour_db;
  figures["result"] = grade_name(result.grade);
  result.figures = std::move(figures);
  return result;
}

} // namespace gv
