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

// The pitch of a foot over the floor (toes up positive) as its leg goes round a cycle of the gait, for
// a foot that rolls heel to toe. A leg's knee lifts it off the floor for half the cycle and sets it down
// at leg phase 0.3 + π/2, just as the other leg's knee starts to lift. The foot comes down toes up, so
// that its heel, 0.07 behind the ankle, is then lower than the other foot's flat sole and takes the
// body's weight; it is flat soon after and stays flat until its own knee lifts it, so that the heel
// stays down through the stance and no toe pushes the body off it; in the air it turns toes up again.
double foot_pitch(double p) {
  const double strike = 0.25, flat = 0.45, ready = kTau - 0.5;
  const double q = std::fmod(std::fmod(p - 0.3 - M_PI / 2, kTau) + kTau, kTau);
  if (q < flat) return strike * (1 - smoothstep(q / flat));
  if (q < M_PI) return 0;
  if (q < ready) return strike * smoothstep((q - M_PI) / (ready - M_PI));
  return strike;
}

// A gait whose stance foot stays put: the hip's swing covers the ground the root travels in a step.
Angles gait(const Timing& T, double phase, double speed, double cycle, double knee_lift, double arm, double elbow,
            double lean, const Swing& w) {
  double stride = speed * w.stride * cycle / (kTau * T.leg_length);
  double g = T.gain * w.trunk;
  knee_lift *= w.knees;
  arm *= w.arms;
  Angles a;
  a.sway = 0.02 * std::sin(kTau * phase);
  a.surge = 0.01 * std::sin(2 * kTau * phase);
  a.twist = -0.08 * g * std::sin(kTau * phase);
  a.spine_twist = 0.1 * g * std::sin(kTau * phase);
  a.tilt = 0.03 * std::sin(kTau * phase);
  a.lean = lean;
  for (int s = 0; s < 2; ++s) {
    double p = kTau * (phase + 0.5 * s);
    double swing = std::max(0.0, std::cos(p - 0.3));
    a.hip[s] = 0.05 + stride * std::sin(p) + 0.2 * knee_lift * swing * swing;
    a.knee[s] = 0.1 + knee_lift * swing * swing;
    a.ankle[s] = w.heel_first ? foot_pitch(p) - a.hip[s] + a.knee[s] : 0.2 * std::cos(p);
    a.shoulder[s] = -arm * g * std::sin(p);
    a.elbow[s] = elbow + 0.15 * std::max(0.0, -std::sin(p));
  }
  return a;
}

Angles walk(const Timing& T, double phase, const Swing& w) {
  return gait(T, phase, T.walk_speed, T.walk, 0.6, 0.3, 0.3, 0.04, w);
}
Angles jog(const Timing& T, double phase, const Swing& w) {
  return gait(T, phase, T.jog_speed, T.jog, 1.05, 0.45, 1.2, 0.12, w);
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
      return sample(jog(T, (u + o) / T.jog, k.swing(u)), T.jog_speed * k.travel(u + o), jog_lift((u + o) / T.jog));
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
    return sample(a, va * u + (vb - va) * W, (up ? w : 1 - w) * jog_lift(phase));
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
  // A heel strike: the heel is down now, and has been up since it was last down. A foot that rolls
  // heel to toe stands on its heel, so down is within 3 mm of the lowest the heel gets in the motion (a
  // jog's flight may leave a millimetre), and up is 1.5 cm above that: a foot whose heel the other
  // foot's strike lifts a few millimetres late in its stance does not strike again as it settles. The
  // first gait's foot lands on its ball, its heel never nearer the floor than 2.5 cm, so there down
  // and up are both a centimetre above that lowest.
  const double scale = actor.height / 1.75;
  const double down = (take.heel_first ? 0.003 : 0.01) * scale, up = (take.heel_first ? 0.015 : 0.01) * scale;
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
