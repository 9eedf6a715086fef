#include "libshared/lod_levels.h"

namespace gv {

std::vector<int> lod_levels(int N) {
  std::vector<int> levels;
  for (int n = N; levels.size() < 3 && n >= 3; n = (n - 1) / 2 + 1) {
    levels.push_back(n);
    if ((n - 1) % 2 != 0 || (n - 1) / 2 + 1 < 65) break;
  }
  return levels;
}

} // namespace gv
