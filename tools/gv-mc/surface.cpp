#include "tools/gv-mc/surface.h"

#include "libshared/error.h"
#include "libshared/parallel_for.h"

#include <algorithm>
#include <numeric>

namespace gv {
namespace {

// Union-find over vertices joined by triangles.
struct Components {
  std::vector<int> parent;
  explicit Components(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// The neighbours of every vertex, compressed: those of v are neighbour[first[v] .. first[v + 1]).
// On a closed oriented surface each edge is used once in each direction, so the heads of the edges
// leaving v are its neighbours, each once.
struct Rings {
  std::vector<int> first, neighbour;
};

Rings rings_of(std::size_t vertices, const std::vector<std::array<int, 3>>& faces) {
  Rings r;
  r.first.assign(vertices + 1, 0);
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) ++r.first[f[k] + 1];
  for (std::size_t v = 0; v < vertices; ++v) r.first[v + 1] += r.first[v];
  r.neighbour.resize(static_cast<std::size_t>(r.first.back()));
  std::vector<int> fill(r.first.begin(), r.first.end() - 1);
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) r.neighbour[fill[f[k]]++] = f[(k + 1) % 3];
  return r;
}

// One Laplacian step with factor f on every vertex at once (Jacobi) from p into next, so that the
// result does not depend on the order or the thread count.
void laplacian_step(const std::vector<Eigen::Vector3d>& p, std::vector<Eigen::Vector3d>& next, const Rings& r,
                    double f) {
  const std::size_t blocks = (p.size() + 4095) / 4096;
  parallel_for(blocks, [&](std::size_t b) {
    for (std::size_t v = b * 4096, end = std::min(p.size(), v + 4096); v < end; ++v) {
      const int from = r.first[v], to = r.first[v + 1];
      if (from == to) {
        next[v] = p[v];
        continue;
      }
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i = from; i < to; ++i) sum += p[r.neighbour[i]];
      next[v] = p[v] + f * (sum / (to - from) - p[v]);
    }
  });
}

} // namespace

Mesh make_surface(const TriangleSoup& soup, const SurfaceOptions& options, SurfaceReport* report) {
  if (soup.triangles.empty()) throw Error("", "the volume has no surface at this iso value");
  Components components(soup.vertices.size());
  for (const auto& t : soup.triangles) components.join(t[0], t[1]), components.join(t[1], t[2]);
  std::vector<long> faces_of(soup.vertices.size(), 0);
  for (const auto& t : soup.triangles) ++faces_of[components.find(t[0])];
  // The largest component; the lowest root among equals, so the choice is deterministic.
  int keep = static_cast<int>(std::max_element(faces_of.begin(), faces_of.end()) - faces_of.begin());

  std::vector<int> new_index(soup.vertices.size(), -1);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> faces;
  for (const auto& t : soup.triangles) {
    if (components.find(t[0]) != keep) continue;
    std::array<int, 3> f;
    for (int k = 0; k < 3; ++k) {
      int& n = new_index[t[k]];
      if (n < 0) n = static_cast<int>(points.size()), points.push_back(soup.vertices[t[k]]);
      f[k] = n;
    }
    faces.push_back(f);
  }
  if (report) {
    report->components = std::count_if(faces_of.begin(), faces_of.end(), [](long n) { return n > 0; });
    report->dropped_faces = static_cast<long>(soup.triangles.size() - faces.size());
  }

  const Rings rings = rings_of(points.size(), faces);
  std::vector<Eigen::Vector3d> next(points.size());
  for (int i = 0; i < options.smoothing; ++i) {
    laplacian_step(points, next, rings, options.lambda);
    laplacian_step(next, points, rings, options.mu);
  }

  bool refused = false;
  Mesh mesh = mesh_from_arrays(soup_arrays(TriangleSoup{std::move(points), std::move(faces)}), &refused);
  if (refused) throw Error("", "marching cubes made a non-manifold face");
  return mesh;
}

} // namespace gv
