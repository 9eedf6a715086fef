#include "tools/gv-graph/cycle.h"

#include <algorithm>
#include <cmath>

namespace gv::graph {

Cycle find_cycle(const std::vector<FrameDescriptor>& frames, int min_length, int window) {
  const int n = static_cast<int>(frames.size());
  Cycle best;
  if (n < 2 || min_length > n) return best;
  std::vector<double> D(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) D[i * n + j] = D[j * n + i] = frame_distance(frames[i], frames[j]);
  std::vector<double> steps;
  for (int f = 0; f + 1 < n; ++f) steps.push_back(D[f * n + f + 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double step = steps[steps.size() / 2];

  struct Candidate {
    int start, end;
    double distance;
  };
  std::vector<Candidate> candidates;
  for (int length = min_length; length <= n; ++length)
    for (int start = 0; start + length <= n; ++start) {
      const int end = start + length - 1;
      double distance;
      if (start == 0 && end == n - 1) {
        distance = std::abs(D[(n - 1) * n] - step);
      } else {
        double sum = 0;
        int pairs = 0;
        for (int k = -window; k <= window; ++k) {
          int after = end + 1 + k, at = start + k;
          if (after < 0 || after >= n || at < 0 || at >= n) continue;
          sum += D[after * n + at];
          ++pairs;
        }
        distance = sum / pairs;
      }
      candidates.push_back({start, end, distance});
    }
  double lowest = std::numeric_limits<double>::infinity();
  for (const Candidate& c : candidates) lowest = std::min(lowest, c.distance);
  for (const Candidate& c : candidates) {
    if (c.distance > lowest + 0.1 * step) continue;
    // Candidates come shortest first; of one length, the nearest seamless.
    if (best.start >= 0 && c.end - c.start > best.end - best.start) break;
    if (best.start < 0 || c.distance < best.distance) best = {c.start, c.end, c.distance, step};
  }
  return best;
}

} // namespace gv::graph
