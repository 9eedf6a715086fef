#pragma once
// assign_populated(v, n, value): v.assign(n, value), with v's fresh pages mapped by the kernel in one
// call (MADV_POPULATE_WRITE), in transparent huge pages where it can, instead of one page fault per
// 4 KiB on first touch. Under a hypervisor a fault costs several microseconds, and a dense voxel grid of
// a few million voxels spans thousands of pages: for a 5.6 MB grid, 18 ms of CPU time against 4 ms.
// Where the kernel knows neither advice, the pages fault as usual; the contents are the same either way.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gv {

template <class T> void assign_populated(std::vector<T>& v, std::size_t n, const T& value) {
  v.clear();
  v.reserve(n);
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data()), end = begin + n * sizeof(T);
  constexpr std::uintptr_t page = 4096, huge = std::uintptr_t(1) << 21;
  const std::uintptr_t huge_begin = (begin + huge - 1) & ~(huge - 1), huge_end = end & ~(huge - 1);
  if (huge_end > huge_begin) madvise(reinterpret_cast<void*>(huge_begin), huge_end - huge_begin, MADV_HUGEPAGE);
#ifdef MADV_POPULATE_WRITE
  const std::uintptr_t page_begin = (begin + page - 1) & ~(page - 1), page_end = end & ~(page - 1);
  if (page_end > page_begin) madvise(reinterpret_cast<void*>(page_begin), page_end - page_begin, MADV_POPULATE_WRITE);
#endif
  v.assign(n, value);
}

} // namespace gv
