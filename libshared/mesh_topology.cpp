#include "libshared/mesh_topology.h"

#include <algorithm>
#include <numeric>
#include <vector>
#include <utility>

namespace gv {
namespace {

class DisjointSets {
public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

using Edge = std::pair<int, int>;
Edge undirected(int a, int b) { return a < b ? Edge(a, b) : Edge(b, a); }

// The faces around a vertex form one fan on a manifold; more than one fan is a non-manifold vertex.
// Two faces around v are in the same fan when they share an edge (v, w) that has exactly two faces.
long count_fans(int v, const std::vector<int>& around, const Eigen::MatrixX3i& F,
                const std::vector<Edge>& edges, const std::vector<int>& multiplicity) {
  std::vector<std::pair<int, std::size_t>> spokes; // (other vertex w, index of the face in `around`)
  for (std::size_t i = 0; i < around.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (const int w = F(around[i], k); w != v) spokes.emplace_back(w, i);
  std::sort(spokes.begin(), spokes.end());
  DisjointSets fans(around.size());
  for (std::size_t i = 0; i < spokes.size();) {
    std::size_t j = i;
    while (j < spokes.size() && spokes[j].first == spokes[i].first) ++j;
    auto e = std::lower_bound(edges.begin(), edges.end(), undirected(v, spokes[i].first));
    if (j - i == 2 && multiplicity[e - edges.begin()] == 2) fans.join(spokes[i].second, spokes[i + 1].second);
    i = j;
  }
  long count = 0;
  for (std::size_t i = 0; i < around.size(); ++i) count += fans.find(i) == i;
  return count;
}

} // namespace

MeshTopology mesh_topology(const MeshArrays& mesh) {
  const Eigen::MatrixX3i& F = mesh.F;
  const long vertex_count = static_cast<long>(mesh.V.rows());
  MeshTopology t;
  t.vertices = vertex_count;
  t.faces = static_cast<long>(F.rows());

  std::vector<Edge> all;
  all.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) all.push_back(undirected(F(f, k), F(f, (k + 1) % 3)));
  std::sort(all.begin(), all.end());
  std::vector<Edge> edges;
  std::vector<int> multiplicity;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    edges.push_back(all[i]);
    multiplicity.push_back(static_cast<int>(j - i));
    i = j;
  }
  t.edges = static_cast<long>(edges.size());

  // Boundary loops are the cycles of the graph of boundary edges: E − V + C of that graph, which also
  // counts two loops through one vertex as two.
  DisjointSets boundary(vertex_count);
  std::vector<char> on_boundary(vertex_count, 0);
  long boundary_edges = 0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (multiplicity[e] > 2) ++t.non_manifold_edges;
    if (multiplicity[e] != 1) continue;
    ++boundary_edges;
    boundary.join(edges[e].first, edges[e].second);
    on_boundary[edges[e].first] = on_boundary[edges[e].second] = 1;
  }
  long boundary_vertices = 0, boundary_pieces = 0;
  for (long v = 0; v < vertex_count; ++v) {
    if (!on_boundary[v]) continue;
    ++boundary_vertices;
    boundary_pieces += boundary.find(v) == static_cast<std::size_t>(v);
  }
  t.boundary_loops = boundary_edges - boundary_vertices + boundary_pieces;

  DisjointSets pieces(vertex_count);
  std::vector<std::vector<int>> around(vertex_count);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    pieces.join(F(f, 0), F(f, 1));
    pieces.join(F(f, 0), F(f, 2));
    for (int k = 0; k < 3; ++k) around[F(f, k)].push_back(static_cast<int>(f));
  }
  long used = 0;
  for (long v = 0; v < vertex_count; ++v) {
    if (around[v].empty()) {
      ++t.isolated_vertices;
      continue;
    }
    ++used;
    t.components += pieces.find(v) == static_cast<std::size_t>(v);
    if (count_fans(static_cast<int>(v), around[v], F, edges, multiplicity) > 1) ++t.non_manifold_vertices;
  }
  t.euler = used - t.edges + t.faces;
  t.genus = (2 * t.components - t.euler - t.boundary_loops) / 2;
  return t;
}

MeshTopology mesh_topology(const Mesh& mesh) { return mesh_topology(mesh_arrays(mesh)); }

} // namespace gv
