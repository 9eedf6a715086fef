// The canonical subdivision: unit directions, nested level to level, every triangle positive, the
// spherical areas within the ratio MATCHING.md gives (about 2.1 at 257²), and octahedral_subdivide of a
// level giving the next level exactly.
#include "libshared/canonical_directions.h"
#include "libshared/octahedral_grid.h"
#include "libshared/octahedral_subdivide.h"
#include "libshared/spherical_area.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>

namespace gv {
namespace {

TEST(CanonicalDirections, NestedPositiveAndEven) {
  const auto fine = canonical_directions(257), coarse = canonical_directions(65);
  const OctahedralGrid g257 = octahedral_grid(257), g65 = octahedral_grid(65);
  ASSERT_EQ(fine.size(), 65538u);
  for (const auto& d : fine) ASSERT_NEAR(d.norm(), 1, 1e-12);
  for (int v = 0; v < g65.vertices(); ++v) {
    const int p = g65.pixel[static_cast<std::size_t>(v)], r = p / 65, c = p % 65;
    ASSERT_EQ(coarse[static_cast<std::size_t>(v)], fine[static_cast<std::size_t>(g257.vertex_of[static_cast<std::size_t>(4 * r) * 257 + 4 * c])]);
  }
  double least = 1e9, most = 0, total = 0;
  for (const auto& t : g257.triangles) {
    const double a = spherical_area(fine[static_cast<std::size_t>(t[0])], fine[static_cast<std::size_t>(t[1])], fine[static_cast<std::size_t>(t[2])]);
    ASSERT_GT(a, 0);
    least = std::min(least, a), most = std::max(most, a), total += a;
  }
  EXPECT_NEAR(total, 4 * M_PI, 1e-9);
  EXPECT_LT(most / least, 2.3);
  const OctahedralGrid g129 = octahedral_grid(129);
  EXPECT_EQ(octahedral_subdivide(g129, canonical_directions(129), g257), fine);
}

} // namespace
} // namespace gv
