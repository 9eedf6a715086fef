#include "libshared/octahedral_representative.h"

#include "libshared/octahedral.h"

#include <algorithm>

namespace gv {

int octahedral_representative(int index, int N) {
  int last = N - 1, row = index / N, col = index % N;
  if ((row == 0 || row == last) && (col == 0 || col == last)) return 0;
  return std::min(index, octahedral_mirror(index, N));
}

} // namespace gv
