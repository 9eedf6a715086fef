#include "tools/gv-graph/join.h"

#include <algorithm>
#include <set>

namespace gv::graph {
namespace {

int frame_count(const ClipMotion& c) { return static_cast<int>(c.frames.size()); }

// Frame f moved on by k frames: round the cycle in a cyclic clip, -1 past either end of another.
int advance(const ClipMotion& c, int f, int k) {
  if (c.cycle.start >= 0) {
    const int s = c.cycle.start, L = c.cycle.length();
    return s + (((f - s + k) % L) + L) % L;
  }
  int g = f + k;
  return g >= 0 && g < frame_count(c) ? g : -1;
}

// The frames a join may use: the cycle's, or all.
std::vector<int> usable(const ClipMotion& c) {
  std::vector<int> out;
  int first = c.cycle.start >= 0 ? c.cycle.start : 0, last = c.cycle.start >= 0 ? c.cycle.end : frame_count(c) - 1;
  for (int f = first; f <= last; ++f) out.push_back(f);
  return out;
}

// The other clip's strike nearest its joined end (the first after its start, or the last before its
// end): frame and foot, or {-1, -1}.
std::pair<int, int> end_strike(const ClipMotion& other, bool first) {
  std::pair<int, int> best{-1, -1};
  for (int side = 0; side < 2; ++side)
    for (int f : other.strikes[side])
      if (best.first < 0 || (first ? f < best.first : f > best.first)) best = {f, side};
  return best;
}

// Candidates of `clip` for the frame that stands for `other`'s frame `at`: the frames whose distance from
// one of clip's strikes of the same foot is the distance of `at` from other's strike (and their
// neighbours, a frame either way), or all usable frames.
std::vector<std::pair<int, int>> candidates(const ClipMotion& clip, const ClipMotion& other, bool first, int at) {
  std::vector<std::pair<int, int>> out; // frame, strike
  auto [strike, side] = end_strike(other, first);
  if (strike >= 0 && !clip.strikes[side].empty()) {
    std::set<int> seen;
    for (int s : clip.strikes[side])
      for (int d = -1; d <= 1; ++d) {
        int f = advance(clip, s, at - strike + d);
        if (f >= 0 && seen.insert(f).second) out.emplace_back(f, s);
      }
    if (!out.empty()) return out;
  }
  for (int f : usable(clip)) out.emplace_back(f, -1);
  return out;
}

// The mean distance between clip's frames from f on (direction +1) or back (−1) and other's from `at`.
double window_distance(const ClipMotion& clip, int f, const ClipMotion& other, int at, int direction, int window) {
  double sum = 0;
  int pairs = 0;
  for (int k = 0; k <= window; ++k) {
    int a = advance(clip, f, direction * k), b = at + direction * k;
    if (a < 0 || b < 0 || b >= frame_count(other)) break;
    sum += frame_distance(clip.frames[a], other.frames[b]);
    ++pairs;
  }
  return sum / pairs;
}

Join best_join(const ClipMotion& clip, const ClipMotion& other, bool leaving, int window) {
  const int at = leaving ? 0 : frame_count(other) - 1;
  Join best;
  for (auto [f, strike] : candidates(clip, other, leaving, at)) {
    double d = window_distance(clip, f, other, at, leaving ? 1 : -1, window);
    if (d < best.distance) {
      int frame = advance(clip, f, leaving ? -1 : 1);
      if (frame < 0) continue; // nothing before (after) it to leave from (enter at)
      best = {frame, d, strike, f};
    }
  }
  return best;
}

} // namespace

Join leave_for(const ClipMotion& clip, const ClipMotion& next, int window) { return best_join(clip, next, true, window); }

Join enter_from(const ClipMotion& clip, const ClipMotion& previous, int window) {
  return best_join(clip, previous, false, window);
}

} // namespace gv::graph
