#include "tools/gv-export/frame_mesh.h"

#include "libshared/error.h"
#include "libshared/lod_levels.h"
#include "libshared/octahedral.h"
#include "libshared/octahedral_representative.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace gv {

LevelGrid level_grid(int N, int n) {
  std::vector<int> levels = lod_levels(N);
  if (std::find(levels.begin(), levels.end(), n) == levels.end()) {
    std::string sizes;
    for (int l : levels) sizes += (sizes.empty() ? "" : ", ") + std::to_string(l);
    throw UsageError("--size " + std::to_string(n) + ": the clip is " + std::to_string(N) + "², its levels are " + sizes);
  }
  LevelGrid g;
  g.N = N;
  g.n = n;
  g.stride = (N - 1) / (n - 1);
  std::size_t pixels = static_cast<std::size_t>(n) * n;
  g.source.resize(pixels);
  g.uv.resize(pixels);
  for (int i = 0; i < n * n; ++i) {
    // Subsampling maps twins to twins, so the level's own representative is a pixel of the clip's
    // representative pair.
    int r = octahedral_representative(i, n);
    g.source[static_cast<std::size_t>(i)] = (r / n) * g.stride * N + (r % n) * g.stride;
    g.uv[static_cast<std::size_t>(i)] = {(static_cast<float>(i % n) + 0.5f) / static_cast<float>(n),
                                         (static_cast<float>(i / n) + 0.5f) / static_cast<float>(n)};
  }
  for (const auto& t : octahedral_triangles(n))
    g.triangles.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                           static_cast<std::uint32_t>(t[2])});
  return g;
}

Eigen::Vector3d frame_point(const FrameMesh& mesh, const GeometryVideoHeader& header, std::size_t v) {
  const auto& q = mesh.position[v];
  return header.origin + Eigen::Vector3d(q[0], q[1], q[2]).cwiseProduct(header.step);
}

FrameMesh frame_mesh(const GeometryImage& image, const GeometryVideoHeader& header, const LevelGrid& grid) {
  FrameMesh m;
  std::size_t vertices = grid.source.size();
  m.position.resize(vertices);
  m.normal.resize(vertices);
  for (std::size_t v = 0; v < vertices; ++v) {
    std::size_t s = static_cast<std::size_t>(grid.source[v]);
    // The reader gave origin + q·step; q comes back exactly.
    for (int a = 0; a < 3; ++a) {
      long q = std::lround((image.position[s][a] - header.origin[a]) / header.step[a]);
      m.position[v][static_cast<std::size_t>(a)] = static_cast<std::uint16_t>(std::clamp(q, 0L, 65535L));
    }
    // The full image's normal, so that a coarse level keeps the fine level's shading (as gv-play).
    m.normal[v] = image.normal[s];
  }
  double volume = 0;
  for (const auto& t : grid.triangles) {
    Eigen::Vector3d a = frame_point(m, header, t[0]), b = frame_point(m, header, t[1]), c = frame_point(m, header, t[2]);
    volume += a.dot(b.cross(c));
  }
  // The reader's normals follow the file's triangles, so they point inwards exactly when the volume is
  // negative.
  m.reversed = volume < 0;
  if (m.reversed)
    for (auto& n : m.normal) n = -n;
  if (!image.colour.empty()) {
    m.colour.create(grid.n, grid.n, CV_8UC3);
    for (std::size_t v = 0; v < vertices; ++v) {
      const Eigen::Vector3f& c = image.colour[static_cast<std::size_t>(grid.source[v])];
      auto* px = m.colour.ptr<unsigned char>(static_cast<int>(v) / grid.n) + 3 * (static_cast<int>(v) % grid.n);
      for (int a = 0; a < 3; ++a)
        px[2 - a] = static_cast<unsigned char>(std::lround(std::clamp(c[a], 0.0f, 1.0f) * 255.0f));
    }
  }
  return m;
}

} // namespace gv
