#include "tools/gv-play/content.h"

#include "libshared/error.h"
#include "libshared/octahedral.h"
#include "libshared/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace gv {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Six times the signed volume enclosed by the image's triangles.
double signed_volume(const std::vector<Eigen::Vector3f>& position, int N) {
  double volume = 0;
  for (const auto& t : octahedral_triangles(N)) {
    Eigen::Vector3d a = position[t[0]].cast<double>(), b = position[t[1]].cast<double>(),
                    c = position[t[2]].cast<double>();
    volume += a.dot(b.cross(c));
  }
  return volume;
}

void decode(SegmentFrames& s) {
  GeometryVideoReader reader(s.video);
  const GeometryVideoHeader& h = reader.header();
  std::size_t pixels = static_cast<std::size_t>(h.size) * h.size;
  s.geometry.reserve(pixels * 4 * h.frames);
  s.colour.reserve(pixels * 3 * h.frames);
  GeometryImage image;
  int frames = 0;
  while (reader.read(image)) {
    if (frames == 0) s.counter_clockwise = signed_volume(image.position, h.size) >= 0;
    for (std::size_t i = 0; i < pixels; ++i) {
      const Eigen::Vector3f& p = image.position[i];
      s.bounds.extend(p.cast<double>());
      // The reader gave origin + q·step; q comes back exactly, so the shader sees the file's 16 bits.
      for (int a = 0; a < 3; ++a)
        s.geometry.push_back(static_cast<std::uint16_t>(std::lround((p[a] - h.origin[a]) / h.step[a])));
      s.geometry.push_back(pack_normal(image.normal[i]));
      for (int a = 0; a < 3; ++a)
        s.colour.push_back(image.colour.empty()
                               ? 0
                               : static_cast<std::uint8_t>(std::lround(image.colour[i][a] * 255.0f)));
    }
    ++frames;
  }
  if (frames != s.header.frames)
    throw Error(s.video, "holds " + std::to_string(frames) + " frames, its header says " +
                             std::to_string(s.header.frames));
}

} // namespace

std::uint16_t pack_normal(const Eigen::Vector3f& n) {
  Eigen::Vector3f e = n / (std::abs(n.x()) + std::abs(n.y()) + std::abs(n.z()));
  float u = e.x(), v = e.y();
  if (e.z() < 0) {
    u = (1 - std::abs(e.y())) * (e.x() >= 0 ? 1.0f : -1.0f);
    v = (1 - std::abs(e.x())) * (e.y() >= 0 ? 1.0f : -1.0f);
  }
  auto byte = [](float x) { return static_cast<std::uint16_t>(std::lround((std::clamp(x, -1.0f, 1.0f) + 1) * 127.5f)); };
  return static_cast<std::uint16_t>(byte(u) | byte(v) << 8);
}

PlayContent load_content(const std::string& path) {
  PlayContent content;
  std::vector<const MotionClip*> clips;
  if (ends_with(path, ".avi")) {
    GeometryVideoHeader h = read_geometry_video_header(path);
    MotionClip c;
    c.name = std::filesystem::path(path).stem().string();
    c.video = path;
    c.frames = h.frames;
    c.cyclic = true;
    c.root.assign(h.frames, RootPose{});
    content.graph.fps = h.fps;
    content.graph.clips.push_back(c);
    content.single_video = true;
  } else {
    content.graph = read_motion_graph(path);
  }
  for (const auto& c : content.graph.clips) clips.push_back(&c);
  for (const auto& t : content.graph.transitions) clips.push_back(&t);

  std::filesystem::path base = content.single_video ? "" : std::filesystem::path(path).parent_path();
  const SegmentFrames* first = nullptr;
  content.segments.resize(clips.size());
  for (std::size_t i = 0; i < clips.size(); ++i) {
    SegmentFrames& s = content.segments[i];
    s.video = content.single_video ? path : (base / clips[i]->video).string();
    s.header = read_geometry_video_header(s.video);
    if (s.header.frames != clips[i]->frames)
      throw Error(s.video, "holds " + std::to_string(s.header.frames) + " frames, the graph gives " +
                               clips[i]->name + " " + std::to_string(clips[i]->frames));
    if (first && s.header.size != first->header.size)
      throw Error(s.video, "is " + std::to_string(s.header.size) + "², but " + first->video + " is " +
                               std::to_string(first->header.size) + "²: all clips must be of one size");
    if (!first) first = &s;
  }
  content.size = first->header.size;
  parallel_for(content.segments.size(), [&](std::size_t i) { decode(content.segments[i]); });
  return content;
}

} // namespace gv
