#pragma once
// The image pyramid of a weighted colour image on the octahedral layout (Burt & Adelson 1983, on the
// sphere): each level is the one above reduced with the 5-tap binomial kernel, weighted by what each
// pixel holds and padded across the border by the octahedral half-turn (octahedral_wrap), at the next
// coarser octahedral size (2^(k−1) + 1 below 2^k + 1, 129 below 255), down to 3×3. Going back up,
// expand() gives a coarser level's colour at a finer level's pixel, so that a multiresolution blend
// (gv-remesh's fill of unseen pixels) can take from each level what the finer one lacks.
//
//   OctahedralPyramid p({N, colour, weight}); // N·N row-major colour and weight ∈ [0, 1]
//   p.levels[l].colour[i] = ... p.expand(l, row, col) ...;
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace gv {

struct OctahedralPyramid {
  struct Level {
    int N = 0;
    std::vector<Eigen::Vector3f> colour; // weighted mean of what this level holds
    std::vector<float> weight;           // in [0, 1]: how much of the pixel is held
  };
  // levels[0] is the image with its mirrored pixels made equal (mirror_sync); levels.back() is 3×3.
  std::vector<Level> levels;

  explicit OctahedralPyramid(Level image);

  // Level l + 1's current colour at pixel (row, col) of level l, bilinear at the pixel's (u, v); border
  // pixels sample the coarse border only, so that mirrored pixels get the same value.
  Eigen::Vector3f expand(std::size_t l, int row, int col) const;
};

} // namespace gv
