#include "tools/gv-blend/frame_blend.h"

#include "libshared/error.h"
#include "libshared/geometry_image_match.h"

namespace gv::blend {

GeometryImage blend_frames(const GeometryImage& target, const std::string& target_name, const GeometryImage& source,
                           const std::string& source_name, double w, Method method, const match::MatchOptions& options,
                           match::MatchReport* report) {
  if (source.size != target.size)
    throw Error(source_name, std::to_string(source.size) + "² frames, not " + std::to_string(target.size) + "² as " + target_name);
  GeometryImage matched;
  if (method == Method::match) {
    match::MatchReport own;
    matched = match::match_images({source, source_name}, {target, target_name}, options, report ? *report : own);
  }
  const GeometryImage& other = method == Method::match ? matched : source;
  GeometryImage out;
  out.size = target.size;
  out.units = target.units;
  const auto a = static_cast<float>(1 - w), b = static_cast<float>(w);
  out.position.resize(target.position.size());
  for (std::size_t p = 0; p < out.position.size(); ++p) out.position[p] = a * target.position[p] + b * other.position[p];
  if (!target.normal.empty() && !other.normal.empty()) {
    out.normal.resize(target.normal.size());
    for (std::size_t p = 0; p < out.normal.size(); ++p) {
      Eigen::Vector3f n = a * target.normal[p] + b * other.normal[p];
      out.normal[p] = n.squaredNorm() > 0 ? n.normalized() : target.normal[p];
    }
  }
  if (!target.colour.empty() && !other.colour.empty()) {
    out.colour.resize(target.colour.size());
    for (std::size_t p = 0; p < out.colour.size(); ++p) out.colour[p] = a * target.colour[p] + b * other.colour[p];
  }
  return out;
}

} // namespace gv::blend
