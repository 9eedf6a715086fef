#pragma once
// parallel_for(n, f): calls f(i) for i in [0, n) on the context's worker threads. Work items write only
// their own results, so the output is the same whatever the thread count.
//
// Errors are as deterministic as results: when items throw, the one rethrown is that of the lowest
// index, whatever order the threads met them in (a tool reading ten views reports the first bad one,
// as a loop would). Items after a failed one may be skipped: their errors could never be the one shown.
#include "libshared/context.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>

namespace gv {

template <class F> void parallel_for(std::size_t n, F&& f) {
  std::atomic<std::size_t> first_failed{n};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  // More workers than cores only makes TBB complain on stderr; the result is the same either way.
  int threads = static_cast<int>(context().threads), cores = tbb::info::default_concurrency();
  tbb::task_arena arena(threads == 0 || threads > cores ? cores : threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end() && i < first_failed.load(std::memory_order_relaxed); ++i) {
        try {
          f(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (i < first_failed.load()) {
            first_failed = i;
            first_error = std::current_exception();
          }
        }
      }
    });
  });
  if (first_error) std::rethrow_exception(first_error);
}

} // namespace gv
