// gv-export's mesh and file against the properties a glTF consumer relies on: the welded grid's vertex
// count, no degenerate triangle, every triangle facing outwards (also for a frame whose map reverses
// orientation), each seam point shared by the triangles of both sides (the welded mesh is closed), the
// geometry image's box and positions given back within float precision, the animation showing one frame
// at a time, the same bytes twice.
#include "tools/gv-export/export.h"
#include "tools/gv-export/frame_mesh.h"

#include "formats/geometry_video.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"
#include "libshared/octahedral_grid.h"
#include "tests/scratch_dir.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

namespace {

using json = nlohmann::json;

// A person-sized ellipsoid at time t, with a bump that moves, in the octahedral layout; `transposed`
// swaps rows and columns, a map that reverses orientation and keeps the border's symmetry.
gv::GeometryImage ellipsoid(int N, int t, bool transposed) {
  gv::GeometryImage g;
  g.size = N;
  g.position.resize(static_cast<std::size_t>(N) * N);
  g.colour.resize(g.position.size());
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      Eigen::Vector3d d = transposed ? gv::octahedral_direction(c, r, N) : gv::octahedral_direction(r, c, N);
      Eigen::Vector3d bump(std::cos(0.5 * t), std::sin(0.5 * t), 0.2);
      double radius = 1 + 0.1 * std::exp(-(d - bump.normalized()).squaredNorm() / 0.1);
      g.P(r, c) = (Eigen::Vector3d(0.1 * t, 0, 0.9) + radius * Eigen::Vector3d(0.25, 0.18, 0.85).cwiseProduct(d)).cast<float>();
      g.colour[static_cast<std::size_t>(r) * N + c] = (0.5 * (d + Eigen::Vector3d::Ones())).cast<float>();
    }
  return g;
}

void write_clip(const std::string& path, int N, int frames, bool transposed, bool colour = true) {
  Eigen::AlignedBox3f box;
  for (int t = 0; t < frames; ++t)
    for (const auto& p : ellipsoid(N, t, transposed).position) box.extend(p);
  auto h = gv::geometry_video_quantisation(box.min().cast<double>(), box.max().cast<double>(), false, path);
  h.size = N;
  h.level = ellipsoid(N, 0, false).level();
  h.frames = frames;
  h.fps = 20;
  h.colour = colour;
  gv::GeometryVideoWriter writer(path, h);
  for (int t = 0; t < frames; ++t) {
    gv::GeometryImage image = ellipsoid(N, t, transposed);
    if (!colour) image.colour.clear();
    writer.add(image, "frame");
  }
  writer.finish();
}

// The decoded frames, as gv-export reads them.
std::vector<gv::GeometryImage> decode(const std::string& path) {
  gv::GeometryVideoReader reader(path);
  std::vector<gv::GeometryImage> frames;
  gv::GeometryImage image;
  while (reader.read(image)) frames.push_back(image);
  return frames;
}

struct Glb {
  json doc;
  std::vector<unsigned char> bin;
  std::vector<unsigned char> bytes;

  explicit Glb(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
    auto u32 = [&](std::size_t at) {
      std::uint32_t v;
      std::memcpy(&v, &bytes[at], 4);
      return v;
    };
    EXPECT_EQ(u32(0), 0x46546C67u);
    EXPECT_EQ(u32(4), 2u);
    EXPECT_EQ(u32(8), bytes.size());
    std::uint32_t json_length = u32(12);
    EXPECT_EQ(u32(16), 0x4E4F534Au);
    doc = json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
    std::size_t bin_at = 20 + json_length;
    EXPECT_EQ(u32(bin_at + 4), 0x004E4942u);
    bin.assign(bytes.begin() + static_cast<std::ptrdiff_t>(bin_at + 8), bytes.end());
    EXPECT_EQ(bin.size(), u32(bin_at));
  }

  // Element i, component k of an accessor, as a double (normalized integers as glTF maps them).
  double get(int accessor, std::size_t i, int k) const {
    const json& a = doc["accessors"][accessor];
    const json& v = doc["bufferViews"][a["bufferView"].get<int>()];
    static const std::map<int, int> bytes_of = {{5120, 1}, {5123, 2}, {5125, 4}, {5126, 4}};
    int component = bytes_of.at(a["componentType"].get<int>());
    static const std::map<std::string, int> width = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}};
    std::size_t stride = v.value("byteStride", component * width.at(a["type"].get<std::string>()));
    const unsigned char* p = &bin[v.value("byteOffset", std::size_t{0}) + a.value("byteOffset", std::size_t{0}) +
                                  i * stride + static_cast<std::size_t>(k * component)];
    switch (a["componentType"].get<int>()) {
      case 5120: { std::int8_t x; std::memcpy(&x, p, 1); return std::max(x / 127.0, -1.0); }
      case 5123: { std::uint16_t x; std::memcpy(&x, p, 2); return x; }
      case 5125: { std::uint32_t x; std::memcpy(&x, p, 4); return x; }
      default: { float x; std::memcpy(&x, p, 4); return x; }
    }
  }
};

struct FrameInFile {
  std::vector<Eigen::Vector3d> point;   // metres, gv's coordinates
  std::vector<Eigen::Vector3d> normal;  // world, unit
  std::vector<std::array<int, 3>> triangles;
};

// Frame f of clip c as the file gives it, undoing the clip node's dequantisation (translation, scale);
// the character node only turns z up into y up.
FrameInFile frame_in_file(const Glb& g, int c, int f) {
  const json& clip = g.doc["nodes"][g.doc["nodes"][0]["children"][c].get<int>()];
  Eigen::Vector3d origin(clip["translation"][0], clip["translation"][1], clip["translation"][2]);
  int node = clip["children"][f];
  Eigen::Vector3d step = Eigen::Vector3d::Zero();
  // Clip 0's static scale is its step; others hide (0), so take the step from the clip's own animation.
  const json& animation = g.doc["animations"][c];
  for (const auto& ch : animation["channels"])
    if (ch["target"]["node"] == g.doc["nodes"][0]["children"][c]) {
      int output = animation["samplers"][ch["sampler"].get<int>()]["output"];
      step = {g.get(output, 0, 0), g.get(output, 0, 1), g.get(output, 0, 2)};
    }
  const json& primitive = g.doc["meshes"][g.doc["nodes"][node]["mesh"].get<int>()]["primitives"][0];
  int position = primitive["attributes"]["POSITION"], normal = primitive["attributes"]["NORMAL"];
  FrameInFile out;
  std::size_t count = g.doc["accessors"][position]["count"];
  for (std::size_t i = 0; i < count; ++i) {
    Eigen::Vector3d q(g.get(position, i, 0), g.get(position, i, 1), g.get(position, i, 2));
    out.point.push_back(origin + q.cwiseProduct(step));
    Eigen::Vector3d n(g.get(normal, i, 0), g.get(normal, i, 1), g.get(normal, i, 2));
    out.normal.push_back(n.cwiseQuotient(step).normalized());
  }
  int indices = primitive["indices"];
  std::size_t n = g.doc["accessors"][indices]["count"];
  for (std::size_t i = 0; i < n; i += 3)
    out.triangles.push_back({static_cast<int>(g.get(indices, i, 0)), static_cast<int>(g.get(indices, i + 1, 0)),
                             static_cast<int>(g.get(indices, i + 2, 0))});
  return out;
}

class Export : public ::testing::TestWithParam<bool> {}; // transposed: a map that reverses orientation

TEST_P(Export, MeshIsTheWeldedGridFacingOutwards) {
  gv::test::ScratchFolder dir("export");
  const int N = 17, frames = 3;
  write_clip(dir / "clip.avi", N, frames, GetParam());
  gv::export_glb({dir / "clip.avi", dir / "clip.glb", 0});
  Glb g(dir / "clip.glb");
  std::vector<gv::GeometryImage> decoded = decode(dir / "clip.avi");
  const gv::OctahedralGrid grid = gv::octahedral_grid(N);
  ASSERT_EQ(g.doc["nodes"][0]["children"].size(), 1u);

  for (int f = 0; f < frames; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    FrameInFile m = frame_in_file(g, 0, f);
    ASSERT_EQ(m.point.size(), static_cast<std::size_t>(N * N));
    // The transposed map is the one whose triangles are written reversed.
    EXPECT_EQ(gv::frame_mesh(decoded[static_cast<std::size_t>(f)], gv::read_geometry_video_header(dir / "clip.avi"),
                             gv::level_grid(N, N)).reversed, GetParam());
    // Welded by position, the vertices are the octahedral grid's: N² less the seam twins.
    std::map<std::array<double, 3>, int> welded_of;
    std::vector<int> welded(m.point.size());
    for (std::size_t v = 0; v < m.point.size(); ++v)
      welded[v] = welded_of.try_emplace({m.point[v].x(), m.point[v].y(), m.point[v].z()}, static_cast<int>(welded_of.size()))
                      .first->second;
    EXPECT_EQ(static_cast<int>(welded_of.size()), grid.vertices());
    EXPECT_EQ(grid.vertices(), N * N - 2 * N + 3);
    // ... and each welded vertex is the grid's: the pixels the seam rule makes one point.
    for (std::size_t v = 0; v < m.point.size(); ++v)
      EXPECT_EQ(welded[v], welded[static_cast<std::size_t>(grid.pixel[static_cast<std::size_t>(grid.vertex_of[v])])]);

    ASSERT_EQ(m.triangles.size(), static_cast<std::size_t>(2 * (N - 1) * (N - 1)));
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : m.point) centre += p / static_cast<double>(m.point.size());
    double volume = 0;
    std::map<std::pair<int, int>, int> edge_uses;
    std::map<int, std::set<int>> pixels_of_point; // welded seam point → the pixels its triangles use
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d &a = m.point[t[0]], &b = m.point[t[1]], &c = m.point[t[2]];
      Eigen::Vector3d cross = (b - a).cross(c - a);
      EXPECT_GT(cross.norm(), 1e-8) << "degenerate triangle";
      // The surface is star-shaped about its centre: outward is away from it, and the normal agrees.
      EXPECT_GT(cross.dot((a + b + c) / 3 - centre), 0) << "triangle facing inwards";
      EXPECT_GT(cross.normalized().dot(m.normal[t[0]]), 0.5) << "normal against the triangle";
      volume += a.dot(b.cross(c));
      for (int k = 0; k < 3; ++k) {
        int p = welded[t[k]], q = welded[t[(k + 1) % 3]];
        EXPECT_NE(p, q);
        ++edge_uses[{std::min(p, q), std::max(p, q)}];
        pixels_of_point[p].insert(t[k]);
      }
    }
    EXPECT_GT(volume, 0);
    // Closed: every welded edge between exactly two triangles, V − E + F = 2.
    for (const auto& [edge, uses] : edge_uses) EXPECT_EQ(uses, 2);
    EXPECT_EQ(grid.vertices() - static_cast<int>(edge_uses.size()) + static_cast<int>(m.triangles.size()), 2);
    // Every seam point is used by the triangles of each of its pixels' sides.
    for (int i = 0; i < N * N; ++i)
      if (gv::octahedral_mirror(i, N) != i) {
        EXPECT_TRUE(pixels_of_point[welded[static_cast<std::size_t>(i)]].count(i)) << "pixel " << i;
        EXPECT_TRUE(pixels_of_point[welded[static_cast<std::size_t>(i)]].count(gv::octahedral_mirror(i, N))) << "pixel " << i;
      }

    // The decoded frame's positions and box come back within float precision, its normals within 8 bits.
    Eigen::AlignedBox3d box_file, box_image;
    for (std::size_t v = 0; v < m.point.size(); ++v) {
      box_file.extend(m.point[v]);
      box_image.extend(decoded[static_cast<std::size_t>(f)].position[v].cast<double>());
      EXPECT_LT((m.point[v] - decoded[static_cast<std::size_t>(f)].position[v].cast<double>()).norm(), 1e-6);
      EXPECT_GT(m.normal[v].dot(decoded[static_cast<std::size_t>(f)].normal[v].cast<double>() * (GetParam() ? -1 : 1)), 0.999);
    }
    EXPECT_LT((box_file.min() - box_image.min()).norm(), 1e-6);
    EXPECT_LT((box_file.max() - box_image.max()).norm(), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Orientation, Export, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "reversed" : "kept"; });

TEST(Export, AnimationShowsOneFrameAtATime) {
  gv::test::ScratchFolder dir("export");
  const int frames = 4;
  write_clip(dir / "clip.avi", 9, frames, false);
  gv::export_glb({dir / "clip.avi", dir / "clip.glb", 0});
  Glb g(dir / "clip.glb");
  const json& clip = g.doc["nodes"][g.doc["nodes"][0]["children"][0].get<int>()];
  const json& animation = g.doc["animations"][0];
  // The scale of node `node` at time t under STEP interpolation.
  auto scale_at = [&](int node, double t) {
    for (const auto& ch : animation["channels"]) {
      if (ch["target"]["node"] != node) continue;
      EXPECT_EQ(ch["target"]["path"], "scale");
      const json& s = animation["samplers"][ch["sampler"].get<int>()];
      EXPECT_EQ(s["interpolation"], "STEP");
      std::size_t n = g.doc["accessors"][s["input"].get<int>()]["count"], k = 0;
      while (k + 1 < n && g.get(s["input"], k + 1, 0) <= t) ++k;
      return g.get(s["output"], k, 0);
    }
    ADD_FAILURE() << "node " << node << " is not animated";
    return -1.0;
  };
  for (int i = 0; i < frames; ++i)
    for (int f = 0; f < frames; ++f)
      EXPECT_EQ(scale_at(clip["children"][f], (i + 0.5) / 20), f == i ? 1.0 : 0.0) << "time of frame " << i;
  // Without the animation, the first frame shows.
  for (int f = 0; f < frames; ++f)
    EXPECT_EQ(g.doc["nodes"][clip["children"][f].get<int>()]["scale"][0], f == 0 ? 1.0 : 0.0);
}

TEST(Export, CoarserLevelAndSameBytes) {
  gv::test::ScratchFolder dir("export");
  write_clip(dir / "clip.avi", 129, 1, false);
  gv::export_glb({dir / "clip.avi", dir / "a.glb", 65});
  gv::export_glb({dir / "clip.avi", dir / "b.glb", 65});
  Glb a(dir / "a.glb"), b(dir / "b.glb");
  EXPECT_EQ(a.bytes, b.bytes);
  FrameInFile m = frame_in_file(a, 0, 0);
  ASSERT_EQ(m.point.size(), 65u * 65u);
  // Level pixel (r, c) is the clip's (2r, 2c).
  gv::GeometryImage full = decode(dir / "clip.avi")[0];
  EXPECT_LT((m.point[static_cast<std::size_t>(10 * 65 + 20)] - full.P(20, 40).cast<double>()).norm(), 1e-6);
  EXPECT_THROW(gv::export_glb({dir / "clip.avi", dir / "c.glb", 33}), gv::UsageError);
  EXPECT_FALSE(std::filesystem::exists(dir / "c.glb"));
}

TEST(Export, WithoutColourGreyAndNoTexture) {
  gv::test::ScratchFolder dir("export");
  write_clip(dir / "clip.avi", 9, 2, false, false);
  gv::export_glb({dir / "clip.avi", dir / "clip.glb", 0});
  Glb g(dir / "clip.glb");
  EXPECT_FALSE(g.doc.contains("images"));
  EXPECT_FALSE(g.doc.contains("textures"));
  EXPECT_FALSE(g.doc.contains("samplers"));
  for (const auto& mesh : g.doc["meshes"]) EXPECT_FALSE(mesh["primitives"][0]["attributes"].contains("TEXCOORD_0"));
  for (const auto& material : g.doc["materials"])
    EXPECT_EQ(material["pbrMetallicRoughness"]["baseColorFactor"], json::array({0.7, 0.7, 0.7, 1.0}));
  // Every accessor is used: by a mesh, or by the animation.
  std::set<int> used;
  for (const auto& mesh : g.doc["meshes"]) {
    for (const auto& [name, a] : mesh["primitives"][0]["attributes"].items()) used.insert(a.get<int>());
    used.insert(mesh["primitives"][0]["indices"].get<int>());
  }
  for (const auto& s : g.doc["animations"][0]["samplers"]) {
    used.insert(s["input"].get<int>());
    used.insert(s["output"].get<int>());
  }
  EXPECT_EQ(used.size(), g.doc["accessors"].size());
}

} // namespace
