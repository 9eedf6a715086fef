#include "libshared/parallel_for.h"

#include "libshared/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

// Many items fail, at different times on different threads: the error rethrown is always the lowest
// index's, as a plain loop would report it, however the threads happen to run.
TEST(ParallelFor, RethrowsTheLowestFailingItemWhateverTheTiming) {
  for (unsigned threads : {1u, 2u, 4u}) {
    gv::Context c;
    c.threads = threads;
    gv::ScopedContext scope(c);
    for (int round = 0; round < 50; ++round) {
      try {
        gv::parallel_for(64, [&](std::size_t i) {
          // Later items fail sooner, so a first-come rule would report one of them.
          volatile double sink = 0;
          for (std::size_t k = 0; k < (64 - i) * 2000; ++k) sink = sink + 1;
          if (i % 7 == 3) throw gv::Error("item" + std::to_string(i), "bad");
        });
        FAIL() << "no error";
      } catch (const gv::Error& e) {
        ASSERT_EQ(e.file(), "item3") << threads << " threads, round " << round;
      }
    }
  }
}

TEST(ParallelFor, RunsEveryItemOnceWhenNoneFails) {
  std::vector<int> seen(1000, 0);
  gv::parallel_for(seen.size(), [&](std::size_t i) { ++seen[i]; });
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 1000);
}
