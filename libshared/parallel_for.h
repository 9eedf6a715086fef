#pragma once
// parallel_for(n, f): calls f(i) for i in [0, n) on --threads workers. Work items write only their own
// results, so the output is the same whatever the thread count.
#include "libshared/cli.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>

namespace gv {

template <class F> void parallel_for(std::size_t n, F&& f) {
  unsigned threads = common_options().threads;
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
  });
}

} // namespace gv
