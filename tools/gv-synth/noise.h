#pragma once
// Deterministic randomness for gv-synth: the same seed gives the same numbers on every machine and for
// any thread count (no std:: distributions, whose results differ between standard libraries).
#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace gv::synth {

// SplitMix64's finaliser: a well-mixed 64-bit hash.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
inline std::uint64_t mix(std::uint64_t a, std::uint64_t b) { return mix(a ^ mix(b)); }
// Uniform in [0, 1) from a hash.
inline double unit(std::uint64_t h) { return double(h >> 11) * 0x1.0p-53; }

class Random {
public:
  explicit Random(std::uint64_t seed) : state_(mix(seed)) {}
  double uniform(double lo = 0, double hi = 1) { return lo + (hi - lo) * unit(state_ = mix(state_)); }
  int integer(int lo, int hi) { return lo + int(uniform() * (hi - lo + 1)) % (hi - lo + 1); }

private:
  std::uint64_t state_;
};

// Smooth value noise in [-1, 1] with unit lattice spacing.
inline double value_noise(const Eigen::Vector3d& p, std::uint64_t seed) {
  Eigen::Vector3d f(std::floor(p.x()), std::floor(p.y()), std::floor(p.z()));
  Eigen::Vector3d u = p - f;
  u = u.array() * u.array() * (3.0 - 2.0 * u.array());
  auto lattice = [&](int dx, int dy, int dz) {
    std::uint64_t h = mix(mix(mix(seed, std::uint64_t(std::int64_t(f.x()) + dx)), std::uint64_t(std::int64_t(f.y()) + dy)),
                          std::uint64_t(std::int64_t(f.z()) + dz));
    return 2 * unit(h) - 1;
  };
  double x00 = lattice(0, 0, 0) + u.x() * (lattice(1, 0, 0) - lattice(0, 0, 0));
  double x10 = lattice(0, 1, 0) + u.x() * (lattice(1, 1, 0) - lattice(0, 1, 0));
  double x01 = lattice(0, 0, 1) + u.x() * (lattice(1, 0, 1) - lattice(0, 0, 1));
  double x11 = lattice(0, 1, 1) + u.x() * (lattice(1, 1, 1) - lattice(0, 1, 1));
  double y0 = x00 + u.y() * (x10 - x00), y1 = x01 + u.y() * (x11 - x01);
  return y0 + u.z() * (y1 - y0);
}

} // namespace gv::synth
