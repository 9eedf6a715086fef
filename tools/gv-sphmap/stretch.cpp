#include "tools/gv-sphmap/stretch.h"

#include "libshared/parallel_for.h"
#include "tools/gv-sphmap/vertex_rings.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

namespace gv::sphmap {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kEquilateral = 0.3;
constexpr double kMinTargetArea = 1e-3;

// What the energy needs of a face: the surface area W it stands for and the squared length of the edge
// opposite each corner of its target triangle (area W).
struct SurfaceTriangle {
  double area = 0;
  std::array<double, 3> opposite{};
};

// The target triangle is the surface triangle scaled to the area W that the face stands for, blended
// with the equilateral triangle of that area. The scaling keeps room on the sphere for the surface the
// coarse face's collapsed vertices carry (a coarse limb is a thin fan of a few slivers); the equilateral
// part keeps a barrier against squeezing where the surface triangle is itself a sliver.
SurfaceTriangle surface_triangle(const Triangle& t, const std::vector<Vec3>& points, double area) {
  const Vec3 &p0 = points[t[0]], &p1 = points[t[1]], &p2 = points[t[2]];
  std::array<double, 3> e = {(p2 - p1).sqrnorm(), (p0 - p2).sqrnorm(), (p1 - p0).sqrnorm()};
  double own = 0.5 * cross(p1 - p0, p2 - p0).norm();
  double scale = area / std::max(own, kMinTargetArea * area);
  double equilateral = 4 * area / std::sqrt(3.0);
  SurfaceTriangle s{area, {}};
  for (int k = 0; k < 3; ++k) s.opposite[k] = (1 - kEquilateral) * scale * e[k] + kEquilateral * equilateral;
  return s;
}

// A(Δ) |J|² / 2 for the face whose corner at q0 has opposite surface edge e0 (then e1 opposite q1, e2
// opposite q2): |J|² = Σ_i (d_ij · d_ik) |p_j − p_k|² / (2 A_chord)², the cotangent formula. 2 A_chord is
// taken as det[q0, q1, q2], the same for small triangles but zero for three points on a great circle,
// whose chord triangle is large: so the energy is a barrier against every way a spherical triangle dies.
double face_energy(const Vec3& q0, const Vec3& q1, const Vec3& q2, double area, double e0, double e1,
                   double e2) {
  if (!positive(q0, q1, q2)) return kInfinity;
  Vec3 d01 = q1 - q0, d02 = q2 - q0, d12 = q2 - q1;
  double det = dot(q0, cross(d01, d02));
  double twice_chord = det * det;
  double sum = dot(d01, d02) * e0 - dot(d01, d12) * e1 + dot(d02, d12) * e2;
  return 0.5 * area * sum / twice_chord;
}

// The gradient of face_energy with respect to q0 (in space; the caller projects it onto the sphere).
Vec3 face_gradient(const Vec3& q0, const Vec3& q1, const Vec3& q2, double area, double e0, double e1,
                   double e2) {
  Vec3 d01 = q1 - q0, d02 = q2 - q0, d12 = q2 - q1;
  double det = dot(q0, cross(d01, d02));
  double twice_chord = det * det;
  double sum = dot(d01, d02) * e0 - dot(d01, d12) * e1 + dot(d02, d12) * e2;
  Vec3 dsum = -(d01 + d02) * e0 + d12 * (e1 - e2);
  Vec3 dtwice = 2.0 * det * cross(q1, q2);
  return 0.5 * area * (dsum * twice_chord - sum * dtwice) / (twice_chord * twice_chord);
}

class VertexEnergy {
  // f(p, next, previous, ...) for the k-th face of v's ring, v's corner first.
  template <class F> auto corner(int v, int k, const Vec3& p, F f) const {
    int face = rings_.incident[k];
    const Triangle& t = faces_[face];
    int c = t[0] == v ? 0 : t[1] == v ? 1 : 2;
    const SurfaceTriangle& s = surface_[face];
    return f(p, sphere_[t[(c + 1) % 3]], sphere_[t[(c + 2) % 3]], s.area, s.opposite[c],
             s.opposite[(c + 1) % 3], s.opposite[(c + 2) % 3]);
  }

public:
  VertexEnergy(const std::vector<Triangle>& faces, const std::vector<SurfaceTriangle>& surface,
               const VertexRings& rings, const std::vector<Vec3>& sphere)
      : faces_(faces), surface_(surface), rings_(rings), sphere_(sphere) {}

  // The 1-ring's energy with vertex v at p (a unit vector).
  double operator()(int v, const Vec3& p) const {
    double e = 0;
    for (int k = rings_.offset[v]; k < rings_.offset[v + 1] && e < kInfinity; ++k)
      e += corner(v, k, p, face_energy);
    return e;
  }

  // Its gradient at v's own position, in the tangent plane there.
  Vec3 gradient(int v) const {
    const Vec3& p = sphere_[v];
    Vec3 g(0, 0, 0);
    for (int k = rings_.offset[v]; k < rings_.offset[v + 1]; ++k) g += corner(v, k, p, face_gradient);
    return g - dot(g, p) * p;
  }

  // The distance to the nearest ring neighbour: the scale of the moves vertex v can make.
  double ring_size(int v) const {
    double r = kInfinity;
    for (int k = rings_.offset[v]; k < rings_.offset[v + 1]; ++k) {
      auto [a, b] = opposite(faces_[rings_.incident[k]], v);
      r = std::min(r, (sphere_[a] - sphere_[v]).norm());
    }
    return r;
  }

private:
  const std::vector<Triangle>& faces_;
  const std::vector<SurfaceTriangle>& surface_;
  const VertexRings& rings_;
  const std::vector<Vec3>& sphere_;
};

// One step of vertex v down the energy's gradient: a line search from half the ring's size, halving until
// the energy drops, refined by the parabola through the last two tries. Returns how far the vertex moved
// relative to its ring's size.
double relax(int v, std::vector<Vec3>& sphere, const VertexEnergy& energy) {
  const Vec3 s = sphere[v];
  double r = energy.ring_size(v);
  if (!(r > 0) || r == kInfinity) return 0;
  const double e0 = energy(v, s);
  if (e0 == kInfinity) return 0;
  Vec3 down = -energy.gradient(v);
  double g = down.norm();
  if (!(g > 0) || !std::isfinite(g)) return 0;
  down /= g;
  auto along = [&](double t) { return (s + t * down).normalized(); };

  double step = 0.5 * r, e_step = energy(v, along(step));
  for (int k = 0; k < 30 && !(e_step < e0); ++k) {
    step *= 0.5;
    e_step = energy(v, along(step));
  }
  if (!(e_step < e0)) return 0;
  // The parabola through (0, e0), (step / 2, e_half), (step, e_step).
  double e_half = energy(v, along(0.5 * step));
  double best = step, e_best = e_step;
  if (e_half < e_best) {
    best = 0.5 * step;
    e_best = e_half;
  }
  double curvature = e0 - 2 * e_half + e_step;
  if (curvature > 0) {
    double t = 0.5 * step * (0.5 + (e0 - e_half) / curvature);
    t = std::clamp(t, 0.0, 2 * step);
    double e_t = energy(v, along(t));
    if (e_t < e_best) {
      best = t;
      e_best = e_t;
    }
  }
  sphere[v] = along(best);
  return best / r;
}

} // namespace

int optimise_stretch(const std::vector<Triangle>& faces, const std::vector<Vec3>& points,
                     const std::vector<double>& vertex_area, std::vector<Vec3>& sphere,
                     const StretchOptions& options) {
  VertexRings rings = vertex_rings(faces, sphere.size());
  std::vector<SurfaceTriangle> surface(faces.size());
  parallel_for(faces.size(), [&](std::size_t f) {
    double area = 0;
    for (int v : faces[f]) area += vertex_area[v] / (rings.offset[v + 1] - rings.offset[v]);
    surface[f] = surface_triangle(faces[f], points, area);
  });
  VertexEnergy energy(faces, surface, rings, sphere);
  int sweep = 0;
  while (sweep < options.sweeps) {
    ++sweep;
    std::atomic<long> moved_far{0};
    for (auto& colour : rings.colours)
      parallel_for(colour.size(), [&](std::size_t i) {
        if (relax(colour[i], sphere, energy) > options.epsilon) moved_far.fetch_add(1, std::memory_order_relaxed);
      });
    if (moved_far.load() == 0) break;
  }
  return sweep;
}

} // namespace gv::sphmap
