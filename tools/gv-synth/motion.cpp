#include "tools/gv-synth/motion.h"

#include "libshared/error.h"
#include "tools/gv-synth/noise.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>

namespace gv::synth {

const std::vector<std::string>& motion_names() {
  static const std::vector<std::string> names = {"idle",      "walk",      "jog",      "kick",
                                                 "idle-walk", "walk-idle", "walk-jog", "jog-walk"};
  return names;
}

bool is_motion(const std::string& name) {
  const auto& n = motion_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {

using Eigen::Vector3d;
constexpr double kTau = 2 * M_PI;

// Joint angles in radians (flexion forward is positive), offsets of the pelvis in metres.
struct Angles {
  double sway = 0, surge = 0, twist = 0, tilt = 0, lean = 0, spine_twist = 0, head_yaw = 0, head_pitch = 0;
  double hip[2] = {0, 0}, abduction[2] = {0, 0}, knee[2] = {0, 0}, ankle[2] = {0, 0}, shoulder[2] = {0, 0},
         elbow[2] = {0, 0};
};

Angles lerp(const Angles& a, const Angles& b, double w) {
  auto m = [w](double x, double y) { return x + w * (y - x); };
  Angles r;
  r.sway = m(a.sway, b.sway);
  r.surge = m(a.surge, b.surge);
  r.twist = m(a.twist, b.twist);
  r.tilt = m(a.tilt, b.tilt);
  r.lean = m(a.lean, b.lean);
  r.spine_twist = m(a.spine_twist, b.spine_twist);
  r.head_yaw = m(a.head_yaw, b.head_yaw);
  r.head_pitch = m(a.head_pitch, b.head_pitch);
  for (int s = 0; s < 2; ++s) {
    r.hip[s] = m(a.hip[s], b.hip[s]);
    r.abduction[s] = m(a.abduction[s], b.abduction[s]);
    r.knee[s] = m(a.knee[s], b.knee[s]);
    r.ankle[s] = m(a.ankle[s], b.ankle[s]);
    r.shoulder[s] = m(a.shoulder[s], b.shoulder[s]);
    r.elbow[s] = m(a.elbow[s], b.elbow[s]);
  }
  return r;
}

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}
// ∫₀ᵘ smoothstep: what a speed or a phase rate that eases from one value to another integrates to.
double smoothstep_integral(double u) {
  if (u <= 0) return 0;
  if (u >= 1) return 0.5 + (u - 1);
  return u * u * u - 0.5 * u * u * u * u;
}
// Rises from 0 at a to 1 at m and falls back to 0 at b.
double pulse(double u, double a, double m, double b) {
  return u < m ? smoothstep((u - a) / (m - a)) : 1 - smoothstep((u - m) / (b - m));
}

// What a seed changes: cycle lengths in frames, speeds in metres a frame, amplitudes.
struct Timing {
  int idle = 50, walk = 28, jog = 18, kick = 40, transition = 32;
  double walk_speed = 1.3 / kFrameRate, jog_speed = 2.6 / kFrameRate;
  double gain = 1, leg_length = 0.9;
  // A planted gait's legs and feet (PlantedLegs): thigh and shin lengths, the ankle's height over the
  // sole, and how far behind and ahead of the ankle the heel, the toes and their tip reach.
  double thigh = 0.45, shin = 0.45, ankle_height = 0.09, heel_back = 0.07, toe_ahead = 0.17, tip_ahead = 0.2,
         tip_up = 0.01;
};

Timing make_timing(const Actor& actor, std::uint64_t seed) {
  Random rng(mix(seed, 0x7141));
  Timing t;
  t.idle = rng.integer(46, 54);
  t.walk = rng.integer(26, 30);
  t.jog = rng.integer(17, 19);
  t.kick = rng.integer(38, 42);
  t.transition = rng.integer(30, 34);
  t.gain = rng.uniform(0.9, 1.1);
  double scale = actor.height / 1.75;
  t.walk_speed = rng.uniform(1.2, 1.4) * scale / kFrameRate;
  t.jog_speed = rng.uniform(2.4, 2.8) * scale / kFrameRate;
  t.leg_length = actor.bones[kThighL].head.z() - actor.bones[kFootL].head.z();
  const Bone &thigh = actor.bones[kThighL], &shin = actor.bones[kShinL], &foot = actor.bones[kFootL];
  t.thigh = (shin.head - thigh.head).norm();
  t.shin = (foot.head - shin.head).norm();
  t.ankle_height = foot.head.z();
  t.heel_back = 0.07 * scale;
  t.toe_ahead = foot.tail.x() - foot.head.x();
  t.tip_ahead = t.toe_ahead + 0.03 * scale;
  t.tip_up = 0.01 * scale;
  return t;
}

Angles idle(const Timing& T, double t, const Swing& w) {
  double p = kTau * t / T.idle, g = T.gain * w.trunk;
  Angles a;
  a.sway = 0.012 * g * std::sin(p);
  a.tilt = -0.02 * g * std::sin(p);
  a.lean = 0.02 + 0.015 * std::sin(2 * p);
  a.head_yaw = 0.15 * g * std::sin(p + 0.5);
  a.head_pitch = 0.03 * std::sin(2 * p);
  for (int s = 0; s < 2; ++s) {
    double side = s == 0 ? 1 : -1;
    a.hip[s] = 0.03 + 0.02 * side * std::sin(p);
    a.knee[s] = 0.06 + 0.04 * side * std::sin(p);
    a.ankle[s] = 0.03;
    a.shoulder[s] = 0.05 * w.arms * g * std::sin(p + side);
    a.elbow[s] = 0.15 + 0.05 * std::sin(2 * p + side);
  }
  return a;
}

// A planted gait's legs, as they would be with a level pelvis: each foot stays put on the floor through
// its stance while the root travels on, lands heel first and leaves from its toes, and swings through
// the air between. Leg phase g (in cycles) 0 is the heel strike; the stance lasts `duty` of the cycle
// (over a half: both feet are down at once, as in a walk; under: the flight of a jog).
struct PlantedLegs {
  const Timing& T;
  double travel, duty, knee_lift; // root travel over a cycle (metres), stance share, knee lift in swing
  static constexpr double knee = 0.1, strike = 0.2, landing_roll = 0.25, toe_off = 0.5, jog_push = 0.35;

  double reach() const { return travel * duty / 2; } // the ankle's lead on the hip at the strike
  double radius(double k) const { return std::hypot(T.thigh + T.shin * std::cos(k), T.shin * std::sin(k)); }
  // The hip angle that puts the ankle `ahead` metres in front of the hip with the knee bent by k.
  double hip_for(double ahead, double k) const {
    double A = T.thigh + T.shin * std::cos(k), B = T.shin * std::sin(k);
    return std::atan2(B, A) + std::asin(std::clamp(ahead / radius(k), -1.0, 1.0));
  }
  // How far below the hip the lowest of the foot's floor points is (to_pose's: heel, toes and their
  // tip), for the ankle `ahead` of the hip, the knee bent by k and the foot pitched by b (toes up).
  double sole(double ahead, double k, double b) const {
    double h = hip_for(ahead, k), ankle = T.thigh * std::cos(h) + T.shin * std::cos(h - k);
    auto below = [&](double x, double up) { return (T.ankle_height - up) * std::cos(b) - x * std::sin(b); };
    return ankle + std::max({below(-T.heel_back, 0), below(T.toe_ahead, 0), below(T.tip_ahead, T.tip_up)});
  }
  // The ankle's lead on the hip in stance: back at the root's speed, and forward or back as much as
  // the foot's pitch moves the point it stands on, so that the heel stays put as the foot flattens and
  // the toes as it rolls onto them.
  double ahead(double g) const {
    double p = pitch(g);
    double shift = p > 0 ? T.heel_back * (std::cos(p) - 1) - T.ankle_height * std::sin(p)
                         : T.toe_ahead * (1 - std::cos(p)) - T.ankle_height * std::sin(p);
    return reach() - travel * g + shift;
  }
  double heel_off() const { return std::min(0.5, duty) - 0.1; }

  // How far the foot has rolled onto its toes (radians, toes down) at stance phase g.
  double roll(double g) const {
    if (g < heel_off()) return 0;
    if (duty <= 0.5) return jog_push * smoothstep((g - heel_off()) / (duty - heel_off()));
    if (g < 0.5) return landing_roll * smoothstep((g - heel_off()) / 0.1);
    return landing_roll + (toe_off - landing_roll) * smoothstep((g - 0.5) / (duty - 0.5));
  }
  // The knee in stance: straight, except that a walk's rear knee bends as the foot rolls onto its toes
  // so that, while both feet are down, its toes stay as low as the front heel (the knee that shortens
  // the rear leg in the pre-swing). The sole only gets shallower as the knee bends: halving finds it.
  double bent_knee(double g) const {
    double front = sole(ahead(g - 0.5), knee, pitch(g - 0.5));
    double lo = knee, hi = 1.4;
    if (sole(ahead(g), lo, -roll(g)) <= front) return lo;
    for (int i = 0; i < 30; ++i) {
      double mid = 0.5 * (lo + hi);
      (sole(ahead(g), mid, -roll(g)) > front ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  double stance_knee(double g) const {
    if (duty <= 0.5 || g < heel_off()) return knee;
    if (g < 0.5) return knee + (bent_knee(0.5) - knee) * smoothstep((g - heel_off()) / 0.1);
    return bent_knee(g);
  }
  // Hip and knee at leg phase g: in stance the ankle moves back at the root's speed; in swing the hip
  // returns along a cubic whose ends meet the stance's angles and rates, and the knee, straightening
  // from the toe-off, lifts the foot.
  std::pair<double, double> leg(double g) const {
    if (g < duty) {
      double k = stance_knee(g);
      return {hip_for(ahead(g), k), k};
    }
    const double F = reach(), off = stance_knee(duty), s = (g - duty) / (1 - duty);
    const double h0 = hip_for(ahead(duty), off), h1 = hip_for(ahead(0), knee);
    const double R = radius(knee), rate = -travel / std::sqrt(R * R - F * F) * (1 - duty);
    const double s2 = s * s, s3 = s2 * s;
    double h = (2 * s3 - 3 * s2 + 1) * h0 + (s3 - 2 * s2 + s) * rate + (-2 * s3 + 3 * s2) * h1 + (s3 - s2) * rate;
    return {h, knee + (off - knee) * (1 - smoothstep(s)) + knee_lift * std::pow(std::sin(M_PI * s), 2)};
  }
  // The foot's pitch (toes up positive) at leg phase g: toes up at the strike and flat a twelfth of a
  // cycle on; rolling onto its toes until it leaves the floor; toes up again by four fifths of its swing.
  double pitch(double g) const {
    if (g < 1.0 / 12) return strike * (1 - smoothstep(g * 12));
    if (g < duty) return -roll(g);
    return -roll(duty) + (roll(duty) + strike) * smoothstep((g - duty) / (0.8 * (1 - duty)));
  }
};

// A gait whose stance foot stays put: the hip's swing covers the ground the root travels in a step.
Angles gait(const Timing& T, double phase, double speed, double cycle, double knee_lift, double arm, double elbow,
            double lean, double duty, const Swing& w) {
  double stride = speed * w.stride * cycle / (kTau * T.leg_length);
  double g = T.gain * w.trunk;
  knee_lift *= w.knees;
  arm *= w.arms;
  // The trunk's swing keeps the first gait's timing in a planted one too: the pelvis level as a heel
  // strikes, so that the heel meets the floor as its leg reaches it.
  Angles a;
  a.sway = 0.02 * std::sin(kTau * phase);
  a.surge = 0.01 * std::sin(2 * kTau * phase);
  a.twist = -0.08 * g * std::sin(kTau * phase);
  a.spine_twist = 0.1 * g * std::sin(kTau * phase);
  a.tilt = 0.03 * std::sin(kTau * phase);
  a.lean = lean;
  if (w.planted) {
    const PlantedLegs legs{T, speed * w.stride * cycle, duty, knee_lift};
    for (int s = 0; s < 2; ++s) {
      double q = phase + 0.5 * s, leg = q - std::floor(q);
      auto [h, k] = legs.leg(leg);
      a.hip[s] = h;
      a.knee[s] = k;
      a.ankle[s] = legs.pitch(leg) - h + k;
      // The arm swings against its leg: furthest back as that heel strikes.
      a.shoulder[s] = -arm * g * std::cos(kTau * q);
      a.elbow[s] = elbow + 0.15 * std::max(0.0, std::sin(kTau * q));
    }
    return a;
  }
  for (int s = 0; s < 2; ++s) {
    double p = kTau * (phase + 0.5 * s);
    double swing = std::max(0.0, std::cos(p - 0.3));
    a.hip[s] = 0.05 + stride * std::sin(p) + 0.2 * knee_lift * swing * swing;
    a.knee[s] = 0.1 + knee_lift * swing * swing;
    a.ankle[s] = 0.2 * std::cos(p);
    a.shoulder[s] = -arm * g * std::sin(p);
    a.elbow[s] = elbow + 0.15 * std::max(0.0, -std::sin(p));
  }
  return a;
}

// A planted walk's feet are down for 62 % of the cycle each, a jog's for 38 %.
Angles walk(const Timing& T, double phase, const Swing& w) {
  return gait(T, phase, T.walk_speed, T.walk, 0.6, 0.3, 0.3, 0.04, 0.62, w);
}
Angles jog(const Timing& T, double phase, const Swing& w) {
  return gait(T, phase, T.jog_speed, T.jog, 1.05, 0.45, 1.2, 0.12, 0.38, w);
}

// t is the kick's own time, from its start; the idle under it has been going on for `lead` frames more.
Angles kick(const Timing& T, double t, double lead, const Swing& w) {
  Angles a = idle(T, t + lead, w);
  double u = std::clamp(t / T.kick, 0.0, 1.0);
  double windup = pulse(u, 0.1, 0.32, 0.45), strike = pulse(u, 0.38, 0.55, 0.85), stance = pulse(u, 0.0, 0.25, 0.95);
  a.sway += 0.04 * stance;
  a.lean += -0.12 * strike;
  a.hip[1] += -0.35 * windup + 1.15 * T.gain * w.knees * strike;
  a.knee[1] += 1.1 * windup + 0.2 * pulse(u, 0.55, 0.7, 0.9);
  a.ankle[1] += -0.3 * strike;
  a.shoulder[1] += -0.4 * strike;
  a.shoulder[0] += 0.4 * strike;
  a.elbow[0] += 0.3 * strike;
  return a;
}

// A motion at any time t (in frames, fractional and negative allowed: before frame 0 a motion is its
// first gait going on, which is what warms the hem's spring up).
struct Sample {
  Angles angles;
  double x = 0;    // root travel along +x since t = 0
  double lift = 0; // flight of a jog above the floor
};

double jog_lift(double phase) { return 0.03 * (0.5 - 0.5 * std::cos(2 * kTau * phase)); }
// A planted jog is in the air only while both feet are: the last 24 % of each half cycle.
double planted_jog_lift(double phase) {
  double q = 2 * phase - std::floor(2 * phase), air = 1 - 2 * 0.38;
  return q < 1 - air ? 0 : 0.03 * std::pow(std::sin(M_PI * (q - (1 - air)) / air), 2);
}

// The posture a take holds, over whatever the motion's angles are.
Angles held(Angles a, const Take& k) {
  a.lean += k.lean;
  a.head_yaw += k.head_yaw;
  for (double& e : a.elbow) e += k.elbow;
  return a;
}

// The motion as the take performs it, at frame t of the take: u is the performer's time, and the motion
// being left (all of a cyclic one) has been going on for the take's lead already. A transition's blend
// and root travel run on u alone, so that the take still goes the whole way from one motion to the
// other; its stride keeps its nominal length (its root's speed eases between two gaits', and a swelling
// stride on that would have no closed-form travel).
std::function<Sample(double)> motion_function(const std::string& name, const Timing& T, const Take& k) {
  const double L = T.transition, o = k.lead;
  auto sample = [k](Angles a, double x, double lift) { return Sample{held(a, k), x, lift}; };
  if (name == "idle")
    return [=](double t) {
      double u = k.time(t);
      return sample(idle(T, u + o, k.swing(u)), 0, 0);
    };
  if (name == "walk")
    return [=](double t) {
      double u = k.time(t);
      return sample(walk(T, (u + o) / T.walk, k.swing(u)), T.walk_speed * k.travel(u + o), 0);
    };
  if (name == "jog")
    return [=](double t) {
      double u = k.time(t);
      return sample(jog(T, (u + o) / T.jog, k.swing(u)), T.jog_speed * k.travel(u + o), (k.planted ? planted_jog_lift((u + o) / T.jog) : jog_lift((u + o) / T.jog)));
    };
  if (name == "kick")
    return [=](double t) {
      double u = k.time(t);
      return sample(kick(T, u, o, k.swing(u)), 0, 0);
    };
  if (name == "idle-walk")
    return [=](double t) {
      double u = k.time(t), w = smoothstep(u / L);
      Swing s = k.swing(u);
      s.stride = 1;
      return sample(lerp(idle(T, u + o, s), walk(T, (u + o) / T.walk, s), w),
                    T.walk_speed * L * smoothstep_integral(u / L), 0);
    };
  if (name == "walk-idle")
    return [=](double t) {
      double u = k.time(t), w = smoothstep(u / L);
      Swing s = k.swing(u);
      s.stride = 1;
      return sample(lerp(walk(T, (u + o) / T.walk, s), idle(T, u + o, s), w),
                    T.walk_speed * (u - L * smoothstep_integral(u / L)), 0);
    };
  // Between walk and jog the phase runs at a rate easing from one cycle to the other, so both gaits are
  // evaluated in step.
  bool up = name == "walk-jog";
  double ra = 1.0 / (up ? T.walk : T.jog), rb = 1.0 / (up ? T.jog : T.walk);
  double va = up ? T.walk_speed : T.jog_speed, vb = up ? T.jog_speed : T.walk_speed;
  return [=](double t) {
    double u = k.time(t), w = smoothstep(u / L), W = L * smoothstep_integral(u / L);
    double phase = ra * (u + o) + (rb - ra) * W;
    Swing s = k.swing(u);
    s.stride = 1;
    Angles a = lerp(walk(T, phase, s), jog(T, phase, s), up ? w : 1 - w);
    return sample(a, va * u + (vb - va) * W, (up ? w : 1 - w) * (k.planted ? planted_jog_lift(phase) : jog_lift(phase)));
  };
}

Eigen::Matrix3d rot(const Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

// Joint angles to a pose whose lowest sole point touches the floor, plus a jog's flight.
Pose to_pose(const Actor& actor, const Sample& s, double root_x) {
  const Angles& a = s.angles;
  const Vector3d X = Vector3d::UnitX(), Y = Vector3d::UnitY(), Z = Vector3d::UnitZ();
  Pose pose;
  pose.rotation[kPelvis] = rot(Z, a.twist) * rot(X, a.tilt);
  pose.rotation[kSpine] = rot(Y, a.lean) * rot(Z, a.spine_twist * 0.5);
  pose.rotation[kChest] = rot(Z, a.spine_twist * 0.5);
  pose.rotation[kHead] = rot(Z, a.head_yaw) * rot(Y, a.head_pitch);
  const int thigh[2] = {kThighL, kThighR}, shin[2] = {kShinL, kShinR}, foot[2] = {kFootL, kFootR};
  const int upper[2] = {kUpperArmL, kUpperArmR}, fore[2] = {kForearmL, kForearmR};
  for (int side = 0; side < 2; ++side) {
    double y = side == 0 ? 1 : -1;
    pose.rotation[std::size_t(thigh[side])] = rot(Y, -a.hip[side]) * rot(X, y * a.abduction[side]);
    pose.rotation[std::size_t(shin[side])] = rot(Y, a.knee[side]);
    pose.rotation[std::size_t(foot[side])] = rot(Y, -a.ankle[side]);
    pose.rotation[std::size_t(upper[side])] = rot(Y, -a.shoulder[side]);
    pose.rotation[std::size_t(fore[side])] = rot(Y, -a.elbow[side]);
  }
  pose.root = Vector3d(root_x + a.surge, a.sway, actor.bones[kPelvis].head.z());
  auto G = bone_transforms(actor, pose);
  const double s_ = actor.height / 1.75;
  double lowest = 1e9;
  for (int side = 0; side < 2; ++side) {
    const Bone& f = actor.bones[std::size_t(foot[side])];
    for (const Vector3d& p : {Vector3d(f.head.x() - 0.07 * s_, f.head.y(), 0), Vector3d(f.tail.x(), f.tail.y(), 0),
                              Vector3d(f.tail.x() + 0.03 * s_, f.tail.y(), 0.01 * s_)})
      lowest = std::min(lowest, (G[std::size_t(foot[side])] * p).z());
  }
  pose.root.z() += s.lift - lowest;
  return pose;
}

// The hem lags behind the pelvis: d'' = −ω²d − 2ζωd' − p'' (p the pelvis, vertical motion damped to a
// third), integrated from a long warm-up so that a cyclic motion's hem is in its periodic steady state.
std::vector<Vector3d> swing_hem(const Actor& actor, const std::function<Pose(double)>& pose_at, int frames,
                                int warmup_frames) {
  const int substeps = 8;
  const double dt = 1.0 / (kFrameRate * substeps), h = 0.25;
  const double omega = kTau * actor.hem_frequency, zeta = actor.hem_damping;
  auto pelvis = [&](double t) { return pose_at(t).root; };
  auto acceleration = [&](double t) {
    Vector3d a = (pelvis(t + h) - 2 * pelvis(t) + pelvis(t - h)) * (kFrameRate * kFrameRate / (h * h));
    a.z() /= 3;
    return a;
  };
  std::vector<Vector3d> hem(static_cast<std::size_t>(frames));
  Vector3d d = Vector3d::Zero(), v = Vector3d::Zero();
  for (long step = -long(warmup_frames) * substeps; step < long(frames) * substeps; ++step) {
    if (step >= 0 && step % substeps == 0) {
      Vector3d out = d;
      const double limit = 0.05 * actor.height / 1.75;
      if (out.norm() > limit) out *= limit / out.norm();
      hem[std::size_t(step / substeps)] = out;
    }
    double t = double(step) / substeps;
    v += dt * (-omega * omega * d - 2 * zeta * omega * v - acceleration(t));
    d += dt * v;
  }
  return hem;
}

} // namespace

Vector3d heel(const Actor& actor, const Pose& pose, int side) {
  const Bone& f = actor.bones[std::size_t(side == 0 ? kFootL : kFootR)];
  auto G = bone_transforms(actor, pose);
  return G[std::size_t(side == 0 ? kFootL : kFootR)] * Vector3d(f.head.x() - 0.07 * actor.height / 1.75, f.head.y(), 0);
}

Motion make_motion(const Actor& actor, const std::string& name, std::uint64_t seed, int frames,
                   Performance performance) {
  if (!is_motion(name)) throw Error("", "unknown motion '" + name + "'");
  Timing T = make_timing(actor, seed);
  Motion m;
  m.name = name;
  if (name == "idle") m.cycle = T.idle;
  if (name == "walk") m.cycle = T.walk;
  if (name == "jog") m.cycle = T.jog;
  int first_cycle = name == "jog" || name == "jog-walk" ? T.jog : name.rfind("walk", 0) == 0 ? T.walk : T.idle;
  auto index = [](const std::string& n) {
    return int(std::find(motion_names().begin(), motion_names().end(), n) - motion_names().begin());
  };
  const std::string leaves = m.cycle ? name : first_cycle == T.jog ? "jog" : first_cycle == T.walk ? "walk" : "idle";
  const Take take = make_take(performance, seed, index(name), index(leaves), first_cycle);
  auto f = motion_function(name, T, take);
  // A varied cyclic clip holds three cycles, so that each heel strikes three times wherever in the cycle
  // the clip starts: two successive cycles of each foot.
  const bool varied = performance == Performance::varied;
  m.natural_frames = m.cycle ? (varied ? 3 * m.cycle : m.cycle)
                             : name == "kick" ? T.kick : T.transition;
  if (frames <= 0) frames = m.natural_frames;
  // Centre the travel of the natural length on the capture volume.
  double centre = 0.5 * (f(0).x + f(m.natural_frames).x);
  // The cycle's travel as performed exactly: a varied take's cycles each travel a little more or less.
  auto nominal = motion_function(name, T, Take{});
  m.cycle_displacement = Vector3d(m.cycle ? nominal(m.cycle).x - nominal(0).x : 0, 0, 0);
  auto pose_at = [&](double t) { return to_pose(actor, f(t), f(t).x - centre); };

  auto hem = swing_hem(actor, pose_at, frames, 20 * first_cycle);
  for (int i = 0; i < frames; ++i) {
    Pose p = pose_at(i);
    p.hem = hem[std::size_t(i)];
    m.poses.push_back(p);
  }
  // A heel strike: the heel is down now, and has been up since it was last down. A planted foot stands
  // on its heel, so down is within 3 mm of the lowest the heel gets in the motion (a jog's flight may
  // leave a millimetre), and up is 1.5 cm above that: a heel that the other foot's toe-off lifts a few
  // millimetres just after it lands does not strike again as it settles. The first gait's foot lands on
  // its ball, its heel never nearer the floor than 2.5 cm, so there down and up are both a centimetre
  // above that lowest.
  const double scale = actor.height / 1.75;
  const double down = (take.planted ? 0.003 : 0.01) * scale, up = (take.planted ? 0.015 : 0.01) * scale;
  for (int side = 0; side < 2; ++side) {
    std::vector<double> z;
    for (int i = -1; i < frames; ++i) z.push_back(heel(actor, i < 0 ? pose_at(-1) : m.poses[std::size_t(i)], side).z());
    const double lowest = *std::min_element(z.begin(), z.end());
    bool lifted = z[0] >= lowest + up;
    for (int i = 0; i < frames; ++i) {
      double h = z[std::size_t(i) + 1];
      if (lifted && h < lowest + down) {
        m.heel_strikes[std::size_t(side)].push_back(i);
        lifted = false;
      }
      lifted |= h >= lowest + up;
    }
  }
  return m;
}

} // namespace gv::synth
