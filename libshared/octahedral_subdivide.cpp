#include "libshared/octahedral_subdivide.h"

#include "libshared/octahedral.h"

namespace gv {

std::vector<Eigen::Vector3d> octahedral_subdivide(const OctahedralGrid& coarse, const std::vector<Eigen::Vector3d>& directions,
                                                  const OctahedralGrid& fine) {
  const int M = coarse.N, N = fine.N;
  // A coarse edge from pixel (r1, c1) to (r2, c2) is split at fine pixel (r1 + r2, c1 + c2); every fine
  // pixel is one coarse pixel (both even) or the midpoint of exactly one edge of the triangulation.
  std::vector<Eigen::Vector3d> at_pixel(static_cast<std::size_t>(N) * N);
  auto vertex = [&](int p) { return directions[static_cast<std::size_t>(coarse.vertex_of[static_cast<std::size_t>(p)])]; };
  for (const auto& t : octahedral_triangles(M))
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      int r = a / M + b / M, c = a % M + b % M;
      at_pixel[static_cast<std::size_t>(r) * N + c] = (vertex(a) + vertex(b)).normalized();
    }
  for (int p = 0; p < M * M; ++p) at_pixel[static_cast<std::size_t>(2 * (p / M)) * N + 2 * (p % M)] = vertex(p);
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(fine.vertices()));
  for (int v = 0; v < fine.vertices(); ++v)
    out[static_cast<std::size_t>(v)] = at_pixel[static_cast<std::size_t>(fine.pixel[static_cast<std::size_t>(v)])];
  return out;
}

} // namespace gv
