#include "tools/gv-synth/performance.h"

#include "libshared/error.h"
#include "tools/gv-synth/noise.h"

#include <cmath>

namespace gv::synth {

namespace {
constexpr double kTau = 2 * M_PI;
}

std::string performance_name(Performance performance) { return performance == Performance::exact ? "exact" : "varied"; }

Performance parse_performance(const std::string& word) {
  if (word == "exact") return Performance::exact;
  if (word == "varied") return Performance::varied;
  throw UsageError("--performance must be exact or varied, not '" + word + "'");
}

double Swell::at(double t) const { return 1 + amplitude * std::sin(kTau * t / period + phase); }

double Swell::integral(double t) const {
  return t + amplitude * period / kTau * (std::cos(phase) - std::cos(kTau * t / period + phase));
}

Swing Take::swing(double performer_time) const {
  return {stride.at(performer_time), trunk.at(performer_time), arms.at(performer_time), knees.at(performer_time),
          planted};
}

namespace {

struct Posture {
  double lean = 0, head_yaw = 0, elbow = 0;
};

// The posture of a cyclic motion's take, a little off the motion's own.
Posture cyclic_posture(std::uint64_t seed, int motion) {
  Random rng(mix(mix(seed, 0x905e), std::uint64_t(motion)));
  return {rng.uniform(-0.015, 0.015), rng.uniform(-0.04, 0.04), rng.uniform(-0.04, 0.04)};
}

// Off by 0.6 to 1 of `most` either way: never the same.
double apart(Random& rng, double most) { return (rng.uniform() < 0.5 ? -1 : 1) * most * rng.uniform(0.6, 1.0); }

} // namespace

Take make_take(Performance performance, std::uint64_t seed, int motion, int leaves, double cycle) {
  Take k;
  if (performance == Performance::exact) return k;
  Random rng(mix(mix(seed, 0x7a4e), std::uint64_t(motion)));
  const bool cyclic = motion == leaves;
  // A cyclic clip starts anywhere in its cycle; a transition or the kick a few frames into the gait it
  // leaves, so that its first frame is no frame of that gait's clip.
  k.lead = cyclic ? rng.uniform(0, cycle) : rng.uniform(3, 8);
  // The pace swells over two cycles, so that one cycle is quicker and the next slower, by up to 2/π of
  // the swell's amplitude, 1.4 frames; and drifts more slowly, over three to four cycles, so that it
  // does not repeat every two cycles either (a clip's best loop would then be two cycles long).
  // Measured between the strikes of a heel, successive cycles differ by 2 frames at most, and by 1 or
  // 2 for at least one heel in 22 of seeds 1-12's 24 walks and jogs (whole frames hide the rest). The
  // swell is 5.4 % of a 26-frame walk's pace, 8 % of a 17-frame jog's, 2.8 % of a 50-frame idle's.
  k.pace = {1.4 / cycle, 2 * cycle, rng.uniform(0, kTau)};
  k.tempo = {0.2 / cycle, rng.uniform(3.1, 4.3) * cycle, rng.uniform(0, kTau)};
  // The swings swell over periods that are no whole number of cycles, so that a frame one cycle on
  // never finds the same pose.
  k.stride = {0.03, rng.uniform(1.3, 1.7) * cycle, rng.uniform(0, kTau)};
  k.trunk = {0.06, rng.uniform(1.5, 2.3) * cycle, rng.uniform(0, kTau)};
  k.arms = {0.06, rng.uniform(1.2, 1.8) * cycle, rng.uniform(0, kTau)};
  k.knees = {0.04, rng.uniform(1.4, 2.0) * cycle, rng.uniform(0, kTau)};
  // A transition's take stands a little differently from the take of the motion it leaves (and the
  // kick from the idle's), so that neither its first frame nor, for the walk-idle, its last is a pose
  // of that clip: 1 to 2 cm at the hands, the head and the shoulders.
  Posture p = cyclic_posture(seed, leaves);
  if (!cyclic) p = {p.lean + apart(rng, 0.02), p.head_yaw + apart(rng, 0.05), p.elbow + apart(rng, 0.05)};
  k.lean = p.lean;
  k.head_yaw = p.head_yaw;
  k.elbow = p.elbow;
  k.planted = true;
  return k;
}

} // namespace gv::synth
