#include "libshared/canonical_directions.h"

#include "libshared/octahedral.h"
#include "libshared/octahedral_grid.h"
#include "libshared/octahedral_subdivide.h"

namespace gv {

std::vector<Eigen::Vector3d> canonical_directions(int M) {
  OctahedralGrid grid = octahedral_grid(3);
  std::vector<Eigen::Vector3d> s(static_cast<std::size_t>(grid.vertices()));
  for (int v = 0; v < grid.vertices(); ++v) { // the octahedron's six vertices, exactly
    const int p = grid.pixel[static_cast<std::size_t>(v)];
    s[static_cast<std::size_t>(v)] = octahedral_direction(p / 3, p % 3, 3);
  }
  while (grid.N < M) {
    OctahedralGrid finer = octahedral_grid(2 * grid.N - 1);
    s = octahedral_subdivide(grid, s, finer);
    grid = std::move(finer);
  }
  return s;
}

} // namespace gv
