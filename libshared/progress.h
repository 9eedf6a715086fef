#pragma once
// "gv-x: WHAT 37/120" on stderr, rewritten in place, only when stderr is a terminal, not -q and
// GV_PROGRESS is not 0: silence in a pipe, and in a Makefile that shows a progress line of its own
// (scripts/character.mk sets GV_PROGRESS=0). step() may be called from worker threads.
#include <atomic>
#include <cstddef>
#include <string>

namespace gv {

class Progress {
public:
  Progress(std::string what, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void step(std::size_t n = 1);

private:
  std::string what_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::atomic<int> shown_percent_{-1};
  bool enabled_;
};

} // namespace gv
