#pragma once
// How the actor performs one take of a motion. gv-synth's motions are smooth functions of time (motion.h);
// a take evaluates them at the performer's own time and scales their swings.
//
// An exact take evaluates them as they are: a cycle repeats to the bit, a transition begins on its
// cycle's phase and pose, so clips join with no blending at all. A varied take is what a real actor
// gives, and what makes the paper's matching and blending (§5) necessary: the pace drifts smoothly by a
// few percent, so successive cycles last a frame or two more or less; the stride and the swings of the
// trunk, arms and knees grow and shrink by a few percent, out of step with the cycle, so no cycle
// repeats another; a take begins part way into its motion (a transition or the kick a few frames into
// the gait it leaves); each take holds a slightly different posture; and the gait is planted: a foot
// lands heel first, stays put on the floor while the body goes over it and leaves from its toes (the
// exact take's gait, kept for the bytes its captures are pinned by, lands on the ball of the foot and
// slides it some 35 cm along the floor in a walk).
#include <cstdint>
#include <string>

namespace gv::synth {

enum class Performance { exact, varied };

// "exact" or "varied"; the word of an unknown one is a gv::UsageError.
std::string performance_name(Performance performance);
Performance parse_performance(const std::string& word);

// A slow smooth swell, 1 + amplitude · sin(2π t / period + phase): smooth at every order, so a take
// has no jump anywhere, and integrable in closed form, so a pace or a stride that swells has an exact
// time or root travel at any instant (the hem's spring asks for fractional and negative times).
struct Swell {
  double amplitude = 0, period = 1, phase = 0;
  double at(double t) const;
  double integral(double t) const; // ∫₀ᵗ at; exactly t when the amplitude is 0
};

// How the actor swings at one instant: factors on the motion's swings (1 in an exact take), and
// whether the gait is planted.
struct Swing {
  double stride = 1, trunk = 1, arms = 1, knees = 1;
  bool planted = false;
};

struct Take {
  double lead = 0;       // frames of the motion already performed at the take's first frame
  Swell pace, tempo;     // the performer's time runs at pace.at(t) + tempo.at(t) − 1 frames a frame
  Swell stride, trunk, arms, knees; // over the performer's time
  double lean = 0, head_yaw = 0, elbow = 0; // posture held through the take, radians
  bool planted = false; // a planted gait (an exact take keeps the first gait's legs)

  // The performer's time at frame t of the take (t itself in an exact take).
  double time(double t) const { return t + (pace.integral(t) - t) + (tempo.integral(t) - t); }
  Swing swing(double performer_time) const;
  // ∫₀ᵘ stride: the distance a gait covers by performer time u, in nominal frames of travel (u itself
  // in an exact take), so that the root keeps pace with the stride and the stance foot stays put.
  double travel(double performer_time) const { return stride.integral(performer_time); }
};

// The take of `motion` for a seed, which leaves the motion `leaves` (itself for a cyclic one; both are
// indices into motion_names()); cycle is the length in frames of the cycle the take starts in, which
// sets how slowly things swell. Deterministic: the same arguments give the same take on every machine.
Take make_take(Performance performance, std::uint64_t seed, int motion, int leaves, double cycle);

} // namespace gv::synth
