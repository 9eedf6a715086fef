#include "tools/gv-export/export.h"

#include "formats/file_kind.h"
#include "formats/geometry_video.h"
#include "formats/motion_graph.h"
#include "formats/png.h"
#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/progress.h"
#include "libshared/stats.h"
#include "tools/gv-export/frame_mesh.h"
#include "tools/gv-export/glb.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

namespace gv {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// glTF's numbers for component types, buffer targets, filters and wrapping.
constexpr int kByte = 5120, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kVertices = 34962, kIndices = 34963;
constexpr int kLinear = 9729, kClampToEdge = 33071;
// A vertex: x, y, z as the video's 16 bits and 2 bytes of padding, the normal as 3 signed bytes and one
// of padding: glTF aligns every attribute to 4 bytes.
constexpr int kVertexBytes = 12;

struct Segment {
  std::string name, video;
  GeometryVideoHeader header;
};

// The clips to write, every header read and checked before the first frame is decoded.
std::vector<Segment> segments_of(const std::string& input, double& fps) {
  std::vector<Segment> segments;
  if (file_kind_of_name(input) == FileKind::motion_graph) {
    MotionGraph graph = read_motion_graph(input);
    fps = graph.fps;
    fs::path base = fs::path(input).parent_path();
    for (const auto& clip : graph.clips) {
      Segment s{clip.name, (base / clip.video).string(), {}};
      s.header = read_geometry_video_header(s.video);
      if (s.header.frames != clip.frames)
        throw Error(s.video, "holds " + std::to_string(s.header.frames) + " frames, the graph gives " + clip.name +
                                 " " + std::to_string(clip.frames));
      segments.push_back(std::move(s));
    }
    if (segments.empty()) throw Error(input, "holds no clip");
  } else {
    Segment s{fs::path(input).stem().string(), input, read_geometry_video_header(input)};
    fps = s.header.fps;
    segments.push_back(std::move(s));
  }
  return segments;
}

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// The triangles and texture coordinates of one level, shared by every frame drawn on it.
struct SharedGrid {
  LevelGrid grid;
  int uv = -1;
  int indices[2] = {-1, -1}; // as the file winds them, and reversed
};

class Document {
public:
  Document(const std::string& name, const std::vector<Segment>& segments) {
    glb_.document["asset"] = {{"version", "2.0"}, {"generator", provenance()}};
    glb_.document["extensionsUsed"] = json::array({"KHR_mesh_quantization"});
    glb_.document["extensionsRequired"] = json::array({"KHR_mesh_quantization"});
    glb_.document["scene"] = 0;
    glb_.document["scenes"] = json::array({{{"nodes", json::array({0})}}});
    // gv's world is z up, glTF's y up: a quarter turn about x, (x, y, z) → (x, z, −y).
    const double h = std::sqrt(0.5);
    glb_.add("nodes", {{"name", name}, {"rotation", json::array({-h, 0.0, 0.0, h})}, {"children", json::array()}});
    // Node 0 is the character, then each clip's node followed by its frames' nodes.
    int next = 1;
    for (const auto& s : segments) {
      clip_node_.push_back(next);
      next += 1 + s.header.frames;
    }
  }

  // The clip's node and its frames' nodes and meshes, one frame at a time from the video.
  void add_clip(std::size_t c, const Segment& s, int size, Progress& progress) {
    const GeometryVideoHeader& h = s.header;
    SharedGrid& shared = grid(h.size, size > 0 ? size : h.size);
    const bool first = c == 0;
    json clip = {{"name", s.name},
                 {"translation", vec3(h.origin)},
                 {"scale", vec3(first ? h.step : Eigen::Vector3d(Eigen::Vector3d::Zero()))},
                 {"children", json::array()}};
    GeometryVideoReader reader(s.video);
    GeometryImage image;
    int frame = 0;
    std::vector<json> frames;
    while (frame < h.frames && reader.read(image)) {
      int mesh = add_mesh(s.name + " " + std::to_string(frame), frame_mesh(image, h, shared.grid), h, shared);
      clip["children"].push_back(clip_node_[c] + 1 + frame);
      double visible = frame == 0 ? 1.0 : 0.0;
      frames.push_back({{"name", s.name + " " + std::to_string(frame)},
                        {"mesh", mesh},
                        {"scale", json::array({visible, visible, visible})}});
      ++frame;
      progress.step();
    }
    if (frame != h.frames)
      throw Error(s.video, "holds " + std::to_string(frame) + " frames, its header says " + std::to_string(h.frames));
    glb_.document["nodes"][0]["children"].push_back(clip_node_[c]);
    glb_.add("nodes", std::move(clip));
    for (auto& f : frames) glb_.add("nodes", std::move(f));
  }

  // Clip c's animation: its frames one after the other at fps, every clip's node shown (its dequantising
  // scale) or hidden (0) so that only this clip appears.
  void add_animation(std::size_t c, const std::vector<Segment>& segments, double fps) {
    json animation = {{"name", segments[c].name}, {"samplers", json::array()}, {"channels", json::array()}};
    auto channel = [&](int node, const std::vector<float>& times, const std::vector<float>& values) {
      int input = glb_.add("accessors", {{"bufferView", glb_.add_view(times.data(), times.size() * sizeof(float))},
                                         {"componentType", kFloat},
                                         {"count", times.size()},
                                         {"type", "SCALAR"},
                                         {"min", json::array({static_cast<double>(times.front())})},
                                         {"max", json::array({static_cast<double>(times.back())})}});
      int output = glb_.add("accessors", {{"bufferView", glb_.add_view(values.data(), values.size() * sizeof(float))},
                                          {"componentType", kFloat},
                                          {"count", times.size()},
                                          {"type", "VEC3"}});
      animation["channels"].push_back(
          {{"sampler", animation["samplers"].size()}, {"target", {{"node", node}, {"path", "scale"}}}});
      animation["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", "STEP"}});
    };
    const int frames = segments[c].header.frames;
    for (int i = 0; i < frames; ++i) {
      // Hidden before frame i's time, shown for one frame, hidden after; the last frame holds to the
      // clip's end, frames / fps, so that a loop shows every frame for the same time.
      std::vector<float> times, scale;
      auto key = [&](double t, float s) {
        times.push_back(static_cast<float>(t));
        scale.insert(scale.end(), {s, s, s});
      };
      if (i > 0) key(0, 0);
      key(i / fps, 1);
      key((i + 1) / fps, i + 1 < frames ? 0.0f : 1.0f);
      channel(clip_node_[c] + 1 + i, times, scale);
    }
    for (std::size_t k = 0; k < segments.size(); ++k) {
      Eigen::Vector3f s = Eigen::Vector3f::Zero();
      if (k == c) s = segments[k].header.step.cast<float>();
      channel(clip_node_[k], {0.0f}, {s.x(), s.y(), s.z()});
    }
    glb_.add("animations", std::move(animation));
  }

  std::size_t write(std::ostream& out, const std::string& path) { return glb_.write(out, path); }

private:
  SharedGrid& grid(int N, int n) {
    auto key = std::make_pair(N, n);
    auto it = grids_.find(key);
    if (it != grids_.end()) return it->second;
    SharedGrid& s = grids_[key];
    s.grid = level_grid(N, n);
    return s;
  }

  // Written with the first frame that has colour: a clip without any leaves nothing unused.
  int uv(SharedGrid& s) {
    if (s.uv < 0)
      s.uv = glb_.add("accessors", {{"bufferView", glb_.add_view(s.grid.uv.data(),
                                                                 s.grid.uv.size() * sizeof(Eigen::Vector2f), kVertices)},
                                    {"componentType", kFloat},
                                    {"count", s.grid.uv.size()},
                                    {"type", "VEC2"}});
    return s.uv;
  }

  int indices(SharedGrid& s, bool reversed) {
    int& accessor = s.indices[reversed ? 1 : 0];
    if (accessor >= 0) return accessor;
    // 16-bit indices where they reach (65535 itself is glTF's primitive restart, not an index).
    const bool wide = s.grid.uv.size() > 65535;
    std::vector<std::uint32_t> wide_indices;
    std::vector<std::uint16_t> narrow_indices;
    for (auto t : s.grid.triangles) {
      if (reversed) std::swap(t[1], t[2]);
      for (std::uint32_t i : t) {
        if (wide) wide_indices.push_back(i);
        else narrow_indices.push_back(static_cast<std::uint16_t>(i));
      }
    }
    int view = wide ? glb_.add_view(wide_indices.data(), wide_indices.size() * 4, kIndices)
                    : glb_.add_view(narrow_indices.data(), narrow_indices.size() * 2, kIndices);
    accessor = glb_.add("accessors", {{"bufferView", view},
                                      {"componentType", wide ? kUnsignedInt : kUnsignedShort},
                                      {"count", s.grid.triangles.size() * 3},
                                      {"type", "SCALAR"}});
    return accessor;
  }

  int add_mesh(const std::string& name, const FrameMesh& m, const GeometryVideoHeader& h, SharedGrid& shared) {
    std::size_t vertices = m.position.size();
    std::vector<unsigned char> data(vertices * kVertexBytes, 0);
    std::array<int, 3> lo = {65535, 65535, 65535}, hi = {0, 0, 0};
    const Eigen::Vector3d step = h.step;
    for (std::size_t v = 0; v < vertices; ++v) {
      unsigned char* p = &data[v * kVertexBytes];
      std::memcpy(p, m.position[v].data(), 6);
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min<int>(lo[a], m.position[v][a]);
        hi[a] = std::max<int>(hi[a], m.position[v][a]);
      }
      // The clip's node scales x, y, z by the step, which takes normals by its inverse: a normal is
      // written pre-multiplied by the step so that it comes back as it was.
      Eigen::Vector3d n = m.normal[v].cast<double>().cwiseProduct(step).normalized();
      for (int a = 0; a < 3; ++a) {
        auto q = static_cast<std::int8_t>(std::lround(std::clamp(n[a], -1.0, 1.0) * 127.0));
        std::memcpy(p + 8 + a, &q, 1);
      }
    }
    int view = glb_.add_view(data.data(), data.size(), kVertices, kVertexBytes);
    int position = glb_.add("accessors", {{"bufferView", view},
                                          {"byteOffset", 0},
                                          {"componentType", kUnsignedShort},
                                          {"count", vertices},
                                          {"type", "VEC3"},
                                          {"min", lo},
                                          {"max", hi}});
    int normal = glb_.add("accessors", {{"bufferView", view},
                                        {"byteOffset", 8},
                                        {"componentType", kByte},
                                        {"normalized", true},
                                        {"count", vertices},
                                        {"type", "VEC3"}});
    json attributes = {{"POSITION", position}, {"NORMAL", normal}};
    json pbr = {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0}};
    if (m.colour.empty()) {
      pbr["baseColorFactor"] = json::array({0.7, 0.7, 0.7, 1.0}); // gv-play's grey
    } else {
      std::vector<unsigned char> png = png_bytes(m.colour);
      int image = glb_.add("images", {{"bufferView", glb_.add_view(png.data(), png.size())}, {"mimeType", "image/png"}});
      if (!glb_.document.contains("samplers"))
        glb_.add("samplers", {{"magFilter", kLinear}, {"minFilter", kLinear}, {"wrapS", kClampToEdge}, {"wrapT", kClampToEdge}});
      int texture = glb_.add("textures", {{"sampler", 0}, {"source", image}});
      pbr["baseColorTexture"] = {{"index", texture}};
      attributes["TEXCOORD_0"] = uv(shared);
    }
    int material = glb_.add("materials", {{"name", name}, {"pbrMetallicRoughness", pbr}});
    return glb_.add("meshes", {{"name", name},
                               {"primitives", json::array({{{"attributes", attributes},
                                                            {"indices", indices(shared, m.reversed)},
                                                            {"material", material}}})}});
  }

  Glb glb_;
  std::vector<int> clip_node_;
  std::map<std::pair<int, int>, SharedGrid> grids_;
};

} // namespace

ExportSummary export_glb(const ExportOptions& options) {
  double fps = 25;
  std::vector<Segment> segments = segments_of(options.input, fps);
  for (const auto& s : segments)
    if (options.size > 0) level_grid(s.header.size, options.size); // a --size that fits no clip, before the work
  AtomicOutput out(options.output);

  ExportSummary summary;
  for (const auto& s : segments) summary.frames += s.header.frames;
  summary.clips = static_cast<int>(segments.size());
  Document document(fs::path(options.input).stem().string(), segments);
  {
    Timer timer("frames");
    Progress progress("frames", static_cast<std::size_t>(summary.frames));
    for (std::size_t c = 0; c < segments.size(); ++c) document.add_clip(c, segments[c], options.size, progress);
  }
  for (std::size_t c = 0; c < segments.size(); ++c) document.add_animation(c, segments, fps);

  std::ofstream file(out.temp_path(), std::ios::binary);
  summary.bytes = document.write(file, options.output);
  file.close();
  if (!file) throw Error(options.output, "cannot write: " + std::string(std::strerror(errno)));
  out.commit();
  stats()["clips"] = summary.clips;
  stats()["frames"] = summary.frames;
  stats()["size"] = options.size > 0 ? options.size : segments.front().header.size;
  stats()["bytes"] = summary.bytes;
  stats()["bytes_per_frame"] = summary.bytes / static_cast<std::size_t>(std::max(summary.frames, 1));
  return summary;
}

} // namespace gv
