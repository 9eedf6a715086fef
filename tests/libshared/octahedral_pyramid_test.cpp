// The octahedral image pyramid: the sizes of its levels, the seam identities on every level, constants
// kept, and the weights respected across the border.
#include "libshared/octahedral_pyramid.h"
#include "libshared/octahedral_representative.h"

#include <gtest/gtest.h>

namespace gv {
namespace {

OctahedralPyramid::Level constant(int N, float value, float weight) {
  OctahedralPyramid::Level image;
  image.N = N;
  image.colour.assign(static_cast<std::size_t>(N) * N, Eigen::Vector3f::Constant(value));
  image.weight.assign(static_cast<std::size_t>(N) * N, weight);
  return image;
}

TEST(OctahedralPyramid, LevelsHalveDownToThree) {
  std::vector<int> sizes;
  for (const auto& l : OctahedralPyramid(constant(257, 0.5f, 1)).levels) sizes.push_back(l.N);
  EXPECT_EQ(sizes, (std::vector<int>{257, 129, 65, 33, 17, 9, 5, 3}));
  sizes.clear();
  for (const auto& l : OctahedralPyramid(constant(255, 0.5f, 1)).levels) sizes.push_back(l.N);
  EXPECT_EQ(sizes, (std::vector<int>{255, 129, 65, 33, 17, 9, 5, 3}));
}

TEST(OctahedralPyramid, KeepsAConstantAndItsWeight) {
  OctahedralPyramid p(constant(33, 0.25f, 1));
  for (std::size_t l = 0; l < p.levels.size(); ++l) {
    for (std::size_t i = 0; i < p.levels[l].colour.size(); ++i) {
      EXPECT_NEAR(p.levels[l].colour[i].x(), 0.25f, 1e-6f);
      EXPECT_NEAR(p.levels[l].weight[i], 1.0f, 1e-6f);
    }
    if (l + 1 == p.levels.size()) continue;
    for (int r = 0; r < p.levels[l].N; ++r)
      for (int c = 0; c < p.levels[l].N; ++c) EXPECT_NEAR(p.expand(l, r, c).x(), 0.25f, 1e-6f);
  }
}

TEST(OctahedralPyramid, EveryLevelObeysTheSeam) {
  const int N = 65;
  OctahedralPyramid::Level image = constant(N, 0, 0);
  // One seen patch on the border: its colour must reach the coarse levels on both sides of the seam.
  for (int c = 20; c < 30; ++c) {
    image.colour[static_cast<std::size_t>(c)] = Eigen::Vector3f(1, 0, 0);
    image.weight[static_cast<std::size_t>(c)] = 1;
  }
  OctahedralPyramid p(image);
  for (const auto& level : p.levels)
    for (int i = 0; i < level.N * level.N; ++i) {
      const auto r = static_cast<std::size_t>(octahedral_representative(i, level.N));
      ASSERT_EQ(level.colour[static_cast<std::size_t>(i)], level.colour[r]) << level.N << " " << i;
      ASSERT_EQ(level.weight[static_cast<std::size_t>(i)], level.weight[r]) << level.N << " " << i;
    }
  // Where anything was seen, it was red.
  for (const auto& level : p.levels)
    for (std::size_t i = 0; i < level.colour.size(); ++i) {
      if (level.weight[i] > 0) EXPECT_NEAR(level.colour[i].x(), 1.0f, 1e-6f);
    }
}

} // namespace
} // namespace gv
