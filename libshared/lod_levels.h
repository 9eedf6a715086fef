#pragma once
// The levels of detail of an N² geometry image, as gv-play draws them and gv-export writes them: each
// level every 2nd pixel of the one before in both directions, which on the octahedral layout (N = 2^k + 1)
// is again the octahedral layout, its border again symmetric. Down to 65² and at most three levels
// (257, 129, 65).
#include <vector>

namespace gv {

// N of each level of an N² image, finest first: {257, 129, 65} for 257, {N} when N − 1 is odd.
std::vector<int> lod_levels(int N);

} // namespace gv
