#pragma once
// parallel_for(n, f): calls f(i) for i in [0, n) on --threads workers. Work items write only their own
// results, so the output is the same whatever the thread count.
#include "libshared/cli.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>

namespace gv {

template <class F> void parallel_for(std::size_t n, F&& f) {
  // More workers than cores only makes TBB complain on stderr; the result is the same either way.
  int threads = static_cast<int>(common_options().threads), cores = tbb::info::default_concurrency();
  tbb::task_arena arena(threads == 0 || threads > cores ? cores : threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
  });
}

} // namespace gv
