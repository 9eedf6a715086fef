#include "libshared/octahedral_pyramid.h"

#include "libshared/mirror_sync.h"
#include "libshared/octahedral.h"
#include "libshared/octahedral_representative.h"

#include <algorithm>
#include <cmath>

namespace gv {
namespace {

using Level = OctahedralPyramid::Level;

// The next coarser octahedral size: 2^(k−1) + 1 below 2^k + 1, and 129 below 255.
int coarser(int N) {
  int k = static_cast<int>(std::ceil(std::log2(static_cast<double>(N - 1))));
  return (1 << (k - 1)) + 1;
}

Level reduce(const Level& fine) {
  static const float kernel[5] = {1 / 16.f, 4 / 16.f, 6 / 16.f, 4 / 16.f, 1 / 16.f};
  Level coarse;
  coarse.N = coarser(fine.N);
  const int M = coarse.N;
  coarse.colour.assign(static_cast<std::size_t>(M) * M, Eigen::Vector3f::Zero());
  coarse.weight.assign(static_cast<std::size_t>(M) * M, 0.0f);
  const double scale = static_cast<double>(fine.N - 1) / (M - 1);
  for (int R = 0; R < M; ++R)
    for (int C = 0; C < M; ++C) {
      const std::size_t i = static_cast<std::size_t>(R) * M + C;
      if (octahedral_representative(static_cast<int>(i), M) != static_cast<int>(i)) continue;
      const int r0 = static_cast<int>(std::lround(R * scale)), c0 = static_cast<int>(std::lround(C * scale));
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      float weight = 0;
      for (int dr = -2; dr <= 2; ++dr)
        for (int dc = -2; dc <= 2; ++dc) {
          auto [r, c] = octahedral_wrap(r0 + dr, c0 + dc, fine.N);
          const std::size_t j = static_cast<std::size_t>(r) * fine.N + c;
          float k = kernel[dr + 2] * kernel[dc + 2] * fine.weight[j];
          sum += k * fine.colour[j];
          weight += k;
        }
      coarse.weight[i] = weight;
      coarse.colour[i] = weight > 0 ? Eigen::Vector3f(sum / weight) : Eigen::Vector3f::Zero();
    }
  mirror_sync(coarse.colour, M);
  mirror_sync(coarse.weight, M);
  return coarse;
}

} // namespace

OctahedralPyramid::OctahedralPyramid(Level image) {
  mirror_sync(image.colour, image.N);
  mirror_sync(image.weight, image.N);
  levels.push_back(std::move(image));
  while (levels.back().N > 3) levels.push_back(reduce(levels.back()));
}

Eigen::Vector3f OctahedralPyramid::expand(std::size_t l, int row, int col) const {
  const Level& coarse = levels[l + 1];
  const int N = levels[l].N, M = coarse.N;
  const double scale = static_cast<double>(M - 1) / (N - 1);
  const double y = row * scale, x = col * scale;
  const int r0 = std::min(static_cast<int>(y), M - 2), c0 = std::min(static_cast<int>(x), M - 2);
  const float fy = static_cast<float>(y - r0), fx = static_cast<float>(x - c0);
  auto at = [&](int r, int c) { return coarse.colour[static_cast<std::size_t>(r) * M + c]; };
  return (1 - fy) * ((1 - fx) * at(r0, c0) + fx * at(r0, c0 + 1)) + fy * ((1 - fx) * at(r0 + 1, c0) + fx * at(r0 + 1, c0 + 1));
}

} // namespace gv
