#include "libshared/progress.h"

#include "libshared/context.h"

#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <unistd.h>

namespace gv {

namespace {
bool progress_wanted() {
  const char* setting = std::getenv("GV_PROGRESS");
  return ::isatty(2) && !context().quiet && !(setting && std::string_view(setting) == "0");
}
} // namespace

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), enabled_(total > 0 && progress_wanted()) {}

Progress::~Progress() {
  if (enabled_ && shown_percent_ >= 0) std::fprintf(stderr, "\r\033[K");
}

void Progress::step(std::size_t n) {
  if (!enabled_) return;
  std::size_t done = done_ += n;
  int percent = static_cast<int>(100 * done / total_);
  int shown = shown_percent_.load();
  if (percent != shown && shown_percent_.compare_exchange_strong(shown, percent))
    std::fprintf(stderr, "\r%s: %s %zu/%zu", tool_name().c_str(), what_.c_str(), done, total_);
}

} // namespace gv
