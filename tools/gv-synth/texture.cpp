#include "tools/gv-synth/texture.h"

#include "tools/gv-synth/noise.h"

#include <algorithm>
#include <cmath>

namespace gv::synth {

namespace {

using Eigen::Vector3d;

double octaves(const Vector3d& p, std::uint64_t seed, double scale) {
  return 0.6 * value_noise(p / scale, seed) + 0.3 * value_noise(p / (scale * 0.37), seed + 1) +
         0.1 * value_noise(p / (scale * 0.13), seed + 2);
}

Vector3d shirt(const Actor& a, const Vector3d& p) {
  const Style& st = a.style;
  // Horizontal stripes with a thin pin stripe between them, and a fine weave.
  double phase = p.z() / st.stripe_period;
  double stripe = 0.5 + 0.5 * std::sin(2 * M_PI * phase);
  stripe = std::clamp((stripe - 0.35) * 4, 0.0, 1.0);
  double pin = std::abs(std::sin(M_PI * (phase + 0.25))) > 0.97 ? 1 : 0;
  Vector3d c = st.shirt + stripe * (st.shirt_stripe - st.shirt) * 0.8;
  if (pin) c = 0.6 * c + 0.4 * st.shirt_stripe;
  double weave = 0.04 * std::sin(2 * M_PI * p.x() / 0.004) * std::sin(2 * M_PI * p.z() / 0.004);
  return c * (1 + weave + 0.08 * octaves(p, a.seed + 10, 0.12));
}

Vector3d trousers(const Actor& a, const Vector3d& p) {
  double twill = 0.05 * std::sin(2 * M_PI * (p.z() + p.y() + p.x()) / 0.005);
  return a.style.trousers * (1 + twill + 0.15 * octaves(p, a.seed + 20, 0.08));
}

Vector3d head(const Actor& a, const Vector3d& p) {
  const Style& st = a.style;
  const double s = a.height / 1.75;
  Vector3d centre(0.015 * s, 0, 0.925 * a.height);
  Vector3d q = p - centre;
  // Hair: the top and back of the head, the hairline lower at the back.
  double hairline = 0.035 * s - 0.09 * s * std::clamp(-q.x() / (0.1 * s), 0.0, 1.0);
  if (q.z() > hairline) {
    double streak = 0.15 * value_noise(Vector3d(q.x() / 0.004, q.y() / 0.004, q.z() / 0.05), a.seed + 30);
    return st.hair * (1 + streak);
  }
  Vector3d c = st.skin * (1 + 0.05 * octaves(p, a.seed + 40, 0.05));
  if (q.x() > 0) {
    // Eyes and a mouth on the face, so that it has a front.
    for (double y : {-0.032 * s, 0.032 * s})
      if (std::hypot(q.y() - y, q.z() - 0.012 * s) < 0.011 * s) return Vector3d(0.12, 0.09, 0.08);
    if (std::abs(q.y()) < 0.022 * s && std::abs(q.z() + 0.05 * s) < 0.005 * s) return st.skin.cwiseProduct(Vector3d(0.7, 0.4, 0.4));
  }
  return c;
}

} // namespace

Vector3d albedo(const Actor& a, int bone, const Vector3d& p) {
  const Style& st = a.style;
  const Bone& b = a.bones[std::size_t(bone)];
  Vector3d c;
  switch (b.part) {
  case Part::head: c = head(a, p); break;
  case Part::neck:
  case Part::hand: c = st.skin * (1 + 0.05 * octaves(p, a.seed + 40, 0.05)); break;
  case Part::arm: {
    const Bone& upper = a.bones[std::size_t(b.name.back() == 'L' ? kUpperArmL : kUpperArmR)];
    double along = (p - upper.head).dot((upper.tail - upper.head).normalized());
    c = along < st.sleeve_length ? shirt(a, p) : st.skin * (1 + 0.05 * octaves(p, a.seed + 40, 0.05));
    break;
  }
  case Part::torso: c = p.z() > st.hem_height ? shirt(a, p) : trousers(a, p); break;
  case Part::leg:
  case Part::foot:
    if (p.z() > st.trouser_end) c = trousers(a, p);
    else c = p.z() < 0.012 * a.height / 1.75 ? Vector3d(0.85, 0.84, 0.8) : st.shoes * (1 + 0.1 * octaves(p, a.seed + 50, 0.03));
    break;
  }
  return c.cwiseMax(0.0).cwiseMin(1.0);
}

} // namespace gv::synth
