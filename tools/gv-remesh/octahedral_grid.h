#pragma once
// The N×N octahedral image as the closed mesh it stands for: border pixels that are one point of the
// sphere (octahedral_mirror, and the four corners) become one vertex, so that a filter runs once per
// point and writes every pixel of that point from the one result.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace gv::remesh {

struct OctahedralGrid {
  int N = 0;
  std::vector<int> vertex_of;                 // N·N: the vertex of each pixel
  std::vector<int> pixel;                     // per vertex: its representative (smallest) pixel
  std::vector<std::array<int, 3>> triangles;  // octahedral_triangles(N) on vertices
  std::vector<int> ring_start, ring;          // neighbours of vertex v: ring[ring_start[v] .. ring_start[v+1])
  int vertices() const { return static_cast<int>(pixel.size()); }
};

OctahedralGrid octahedral_grid(int N);

// The smallest pixel identified with `index` (itself off the border; pixel 0 for the four corners).
int octahedral_representative(int index, int N);

// Copies each representative pixel's value onto the pixels identified with it.
template <class T> void mirror_sync(std::vector<T>& pixels, int N) {
  for (int i = 0; i < N * N; ++i) {
    int r = octahedral_representative(i, N);
    if (r != i) pixels[static_cast<std::size_t>(i)] = pixels[static_cast<std::size_t>(r)];
  }
}

} // namespace gv::remesh
