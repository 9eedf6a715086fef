// The octahedral image as a closed mesh: one vertex per point of the sphere, the seam rule, the copy
// onto mirrored pixels.
#include "libshared/mirror_sync.h"
#include "libshared/octahedral.h"
#include "libshared/octahedral_grid.h"
#include "libshared/octahedral_representative.h"

#include <gtest/gtest.h>

namespace gv {
namespace {

TEST(OctahedralGrid, IsAClosedSphere) {
  for (int N : {3, 5, 17, 255, 257}) {
    OctahedralGrid g = octahedral_grid(N);
    EXPECT_EQ(g.vertices(), N * N - 2 * N + 3) << N;
    EXPECT_EQ(g.triangles.size(), 2u * (N - 1) * (N - 1)) << N;
    EXPECT_EQ(g.ring.size(), 3 * g.triangles.size()) << N; // each edge seen from both ends
    // Euler characteristic 2: V − E + F with E = 3F/2.
    EXPECT_EQ(2 * g.vertices() - static_cast<int>(g.triangles.size()), 4) << N;
  }
}

TEST(OctahedralRepresentative, IsTheSmallestPixelOfThePoint) {
  for (int N : {3, 5, 17, 255}) {
    const int last = N - 1;
    for (int i = 0; i < N * N; ++i) {
      int r = octahedral_representative(i, N);
      EXPECT_LE(r, i);
      EXPECT_EQ(octahedral_representative(r, N), r) << N << " " << i;
      // The same point of the sphere.
      EXPECT_LT((octahedral_direction(r / N, r % N, N) - octahedral_direction(i / N, i % N, N)).norm(), 1e-12);
    }
    for (int corner : {0, last, last * N, last * N + last}) EXPECT_EQ(octahedral_representative(corner, N), 0);
    EXPECT_EQ(octahedral_representative(N + 1, N), N + 1); // off the border
  }
}

TEST(MirrorSync, CopiesTheRepresentative) {
  const int N = 9;
  std::vector<int> pixels(N * N);
  for (int i = 0; i < N * N; ++i) pixels[static_cast<std::size_t>(i)] = i;
  mirror_sync(pixels, N);
  for (int i = 0; i < N * N; ++i) EXPECT_EQ(pixels[static_cast<std::size_t>(i)], octahedral_representative(i, N));
  EXPECT_EQ(pixels[N * N - 1], 0);
  EXPECT_EQ(pixels[N - 2], 1); // row 0 folds about its midpoint
}

} // namespace
} // namespace gv
