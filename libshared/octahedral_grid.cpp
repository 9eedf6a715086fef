#include "libshared/octahedral_grid.h"

#include "libshared/octahedral.h"
#include "libshared/octahedral_representative.h"

#include <algorithm>

namespace gv {

OctahedralGrid octahedral_grid(int N) {
  OctahedralGrid g;
  g.N = N;
  g.vertex_of.assign(static_cast<std::size_t>(N) * N, -1);
  for (int i = 0; i < N * N; ++i) {
    int r = octahedral_representative(i, N);
    if (g.vertex_of[static_cast<std::size_t>(r)] < 0) {
      g.vertex_of[static_cast<std::size_t>(r)] = g.vertices();
      g.pixel.push_back(r);
    }
    g.vertex_of[static_cast<std::size_t>(i)] = g.vertex_of[static_cast<std::size_t>(r)];
  }
  std::vector<std::vector<int>> neighbours(g.pixel.size());
  for (auto [a, b, c] : octahedral_triangles(N)) {
    std::array<int, 3> t = {g.vertex_of[a], g.vertex_of[b], g.vertex_of[c]};
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    g.triangles.push_back(t);
    for (int k = 0; k < 3; ++k) {
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  g.ring_start.push_back(0);
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    g.ring.insert(g.ring.end(), n.begin(), n.end());
    g.ring_start.push_back(static_cast<int>(g.ring.size()));
  }
  return g;
}

} // namespace gv
