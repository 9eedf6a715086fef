#pragma once
// The N×N octahedral image as the closed mesh it stands for: border pixels that are one point of the
// sphere (octahedral_representative) become one vertex, so that a filter runs once per point and writes
// every pixel of that point from the one result (mirror_sync).
#include <array>
#include <vector>

namespace gv {

struct OctahedralGrid {
  int N = 0;
  std::vector<int> vertex_of;                 // N·N: the vertex of each pixel
  std::vector<int> pixel;                     // per vertex: its representative (smallest) pixel
  std::vector<std::array<int, 3>> triangles;  // octahedral_triangles(N) on vertices
  std::vector<int> ring_start, ring;          // neighbours of vertex v: ring[ring_start[v] .. ring_start[v+1])
  int vertices() const { return static_cast<int>(pixel.size()); }
};

OctahedralGrid octahedral_grid(int N);

} // namespace gv
