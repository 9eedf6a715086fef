#include "tools/gv-remesh/colour_fill.h"

#include "libshared/octahedral.h"
#include "tools/gv-remesh/octahedral_grid.h"

#include <algorithm>
#include <cmath>

namespace gv::remesh {
namespace {

struct Level {
  int N = 0;
  std::vector<Eigen::Vector3f> colour; // weighted mean of what this level saw
  std::vector<float> weight;           // in [0, 1]: how much of the pixel was seen
};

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

// The coarse level's colour at each fine pixel, bilinear at the pixel's (u, v); border pixels sample the
// coarse border only, so mirrored pixels get the same value.
Eigen::Vector3f expand_at(const Level& coarse, int row, int col, int N) {
  const int M = coarse.N;
  const double scale = static_cast<double>(M - 1) / (N - 1);
  const double y = row * scale, x = col * scale;
  const int r0 = std::min(static_cast<int>(y), M - 2), c0 = std::min(static_cast<int>(x), M - 2);
  const float fy = static_cast<float>(y - r0), fx = static_cast<float>(x - c0);
  auto at = [&](int r, int c) { return coarse.colour[static_cast<std::size_t>(r) * M + c]; };
  return (1 - fy) * ((1 - fx) * at(r0, c0) + fx * at(r0, c0 + 1)) + fy * ((1 - fx) * at(r0 + 1, c0) + fx * at(r0 + 1, c0 + 1));
}

} // namespace

void fill_unseen(std::vector<Eigen::Vector3f>& colour, const std::vector<unsigned char>& seen, int N) {
  if (std::none_of(seen.begin(), seen.end(), [](unsigned char s) { return s != 0; })) return;
  std::vector<Level> levels(1);
  levels[0].N = N;
  levels[0].colour = colour;
  levels[0].weight.resize(seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) levels[0].weight[i] = seen[i] ? 1.0f : 0.0f;
  mirror_sync(levels[0].colour, N);
  mirror_sync(levels[0].weight, N);
  while (levels.back().N > 3) levels.push_back(reduce(levels.back()));
  // What the coarsest level still lacks takes the mean of all it saw.
  Level& top = levels.back();
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  float total = 0;
  for (std::size_t i = 0; i < top.colour.size(); ++i) mean += top.weight[i] * top.colour[i], total += top.weight[i];
  for (std::size_t i = 0; i < top.colour.size(); ++i)
    if (!(top.weight[i] > 0)) top.colour[i] = mean / total;
  for (std::size_t l = levels.size() - 1; l-- > 0;) {
    Level& fine = levels[l];
    const Level& coarse = levels[l + 1];
    for (int r = 0; r < fine.N; ++r)
      for (int c = 0; c < fine.N; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * fine.N + c;
        float w = std::min(fine.weight[i], 1.0f);
        fine.colour[i] = w * fine.colour[i] + (1 - w) * expand_at(coarse, r, c, fine.N);
      }
    mirror_sync(fine.colour, fine.N);
  }
  colour = levels[0].colour;
}

} // namespace gv::remesh
