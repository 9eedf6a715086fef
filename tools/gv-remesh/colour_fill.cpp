#include "tools/gv-remesh/colour_fill.h"

#include "libshared/mirror_sync.h"
#include "libshared/octahedral_pyramid.h"

#include <algorithm>

namespace gv::remesh {

void fill_unseen(std::vector<Eigen::Vector3f>& colour, const std::vector<unsigned char>& seen, int N) {
  if (std::none_of(seen.begin(), seen.end(), [](unsigned char s) { return s != 0; })) return;
  OctahedralPyramid::Level image;
  image.N = N;
  image.colour = colour;
  image.weight.resize(seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) image.weight[i] = seen[i] ? 1.0f : 0.0f;
  OctahedralPyramid pyramid(std::move(image));
  auto& levels = pyramid.levels;
  // What the coarsest level still lacks takes the mean of all it saw.
  auto& top = levels.back();
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  float total = 0;
  for (std::size_t i = 0; i < top.colour.size(); ++i) mean += top.weight[i] * top.colour[i], total += top.weight[i];
  for (std::size_t i = 0; i < top.colour.size(); ++i)
    if (!(top.weight[i] > 0)) top.colour[i] = mean / total;
  for (std::size_t l = levels.size() - 1; l-- > 0;) {
    auto& fine = levels[l];
    for (int r = 0; r < fine.N; ++r)
      for (int c = 0; c < fine.N; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * fine.N + c;
        float w = std::min(fine.weight[i], 1.0f);
        fine.colour[i] = w * fine.colour[i] + (1 - w) * pyramid.expand(l, r, c);
      }
    mirror_sync(fine.colour, fine.N);
  }
  colour = levels[0].colour;
}

} // namespace gv::remesh
