#include "tools/gv-sphmap/vertex_rings.h"

#include <algorithm>

namespace gv::sphmap {

VertexRings vertex_rings(const std::vector<Triangle>& faces, std::size_t n_vertices) {
  VertexRings r;
  r.offset.assign(n_vertices + 1, 0);
  for (auto& t : faces)
    for (int v : t) ++r.offset[v + 1];
  for (std::size_t v = 0; v < n_vertices; ++v) r.offset[v + 1] += r.offset[v];
  r.incident.resize(r.offset.back());
  std::vector<int> fill(r.offset.begin(), r.offset.end() - 1);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int v : faces[f]) r.incident[fill[v]++] = static_cast<int>(f);

  // Greedy, in vertex order.
  std::vector<int> colour(n_vertices, -1);
  std::vector<int> taken;
  for (std::size_t v = 0; v < n_vertices; ++v) {
    if (r.offset[v] == r.offset[v + 1]) continue;
    taken.clear();
    for (int k = r.offset[v]; k < r.offset[v + 1]; ++k)
      for (int u : faces[r.incident[k]])
        if (colour[u] >= 0) taken.push_back(colour[u]);
    int c = 0;
    while (std::find(taken.begin(), taken.end(), c) != taken.end()) ++c;
    colour[v] = c;
    if (c >= static_cast<int>(r.colours.size())) r.colours.resize(c + 1);
    r.colours[c].push_back(static_cast<int>(v));
  }
  return r;
}

} // namespace gv::sphmap
