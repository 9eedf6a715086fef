#include "tools/gv-graph/clip_samples.h"

#include "formats/geometry_video.h"
#include "libshared/error.h"

#include <Eigen/Geometry>

#include <filesystem>

namespace gv::graph {

FrameSamples frame_samples(const std::vector<Eigen::Vector3f>& position, int size, int stride,
                           const FloorFrame& floor) {
  const int n = (size - 1) / stride + 1;
  FrameSamples s;
  s.point.resize(static_cast<std::size_t>(n) * n);
  s.area.assign(s.point.size(), 0.0f);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      Eigen::Vector3d p = position[static_cast<std::size_t>(r * stride) * size + c * stride].cast<double>();
      s.point[static_cast<std::size_t>(r) * n + c] = floor.to_floor(p).cast<float>();
    }
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * n + c, right = i + 1, down = i + n, diagonal = down + 1;
      const Eigen::Vector3f &a = s.point[i], &b = s.point[right], &d = s.point[down], &e = s.point[diagonal];
      float quarter = 0.125f * ((b - a).cross(e - a).norm() + (e - a).cross(d - a).norm());
      for (std::size_t k : {i, right, down, diagonal}) s.area[k] += quarter;
    }
  return s;
}

ClipSamples read_clip_samples(const std::string& path, const FloorFrame& floor) {
  GeometryVideoReader reader(path);
  const GeometryVideoHeader& h = reader.header();
  ClipSamples clip;
  clip.name = std::filesystem::path(path).stem().string();
  clip.path = path;
  clip.fps = h.fps;
  clip.size = h.size;
  const int stride = std::max(1, (h.size - 1) / 128);
  GeometryImage image;
  while (reader.read(image)) clip.frames.push_back(frame_samples(image.position, image.size, stride, floor));
  if (clip.frames.empty()) throw Error(path, "no frames");
  return clip;
}

} // namespace gv::graph
