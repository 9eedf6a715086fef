#pragma once
// Copies each representative pixel's value (octahedral_representative.h) onto the pixels of an N×N
// octahedral image identified with it, so that the border obeys the octahedral symmetry exactly.
#include "libshared/octahedral_representative.h"

#include <vector>

namespace gv {

template <class T> void mirror_sync(std::vector<T>& pixels, int N) {
  for (int i = 0; i < N * N; ++i) {
    int r = octahedral_representative(i, N);
    if (r != i) pixels[static_cast<std::size_t>(i)] = pixels[static_cast<std::size_t>(r)];
  }
}

} // namespace gv
