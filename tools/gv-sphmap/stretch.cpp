#include "tools/gv-sphmap/stretch.h"

#include "libshared/parallel_for.h"
#include "libshared/spherical_positive.h"
#include "tools/gv-sphmap/vertex_rings.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

namespace gv::sphmap {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMinTargetArea = 1e-3;

// The energy is evaluated some hundred million times on a large mesh: plain doubles that the compiler
// keeps in registers, where OpenMesh's vector operators are out-of-line calls.
struct P {
  double x, y, z;
};
inline P load(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline P operator-(const P& a, const P& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline P operator+(const P& a, const P& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline P operator*(double s, const P& a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const P& a, const P& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline P cross(const P& a, const P& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
// The point of the sphere reached from s by the tangent step t·d.
inline P along(const P& s, const P& d, double t) {
  P p = s + t * d;
  return (1.0 / std::sqrt(dot(p, p))) * p;
}

// One face of a vertex's 1-ring as the energy sees it from that vertex v: the next and previous corners
// in the face's turning order, half the surface area W the face stands for, the squared lengths of the
// target triangle's edges opposite v, next and previous (the target triangle has area W), and whether
// the energy is the L4 norm (else the L2).
struct RingFace {
  int next, previous;
  double half_area, e0, e1, e2;
  bool l4;
};

// The target triangle is the surface triangle scaled to the area W that the face stands for: the scaling
// keeps room on the sphere for the surface the coarse face's collapsed vertices carry (a coarse limb is a
// thin fan of a few slivers). At full resolution W is the triangle's own area and the target the
// triangle itself. The normal term (StretchOptions::normal_length) is added unscaled: it measures how much
// the surface turns across the face, which the scaling does not change.
std::array<double, 3> target_edges(const Triangle& t, const std::vector<Vec3>& points,
                                   const std::vector<Vec3>& normals, double normal_length, double area) {
  const Vec3 &p0 = points[t[0]], &p1 = points[t[1]], &p2 = points[t[2]];
  std::array<double, 3> e = {(p2 - p1).sqrnorm(), (p0 - p2).sqrnorm(), (p1 - p0).sqrnorm()};
  double own = 0.5 * OpenMesh::cross(p1 - p0, p2 - p0).norm();
  double scale = area / std::max(own, kMinTargetArea * area);
  for (auto& x : e) x *= scale;
  if (normal_length > 0) {
    const double w = normal_length * normal_length;
    const Vec3 &n0 = normals[t[0]], &n1 = normals[t[1]], &n2 = normals[t[2]];
    e[0] += w * (n2 - n1).sqrnorm();
    e[1] += w * (n0 - n2).sqrnorm();
    e[2] += w * (n1 - n0).sqrnorm();
  }
  return e;
}

// A(Δ) |J|² / 2 for the face (q0, q1, q2) with v at q0, or A(Δ) |J|⁴ / 4 for the L4 norm:
// |J|² = Σ_i (d_ij · d_ik) |p_j − p_k|² / (2 A_chord)², the cotangent formula. 2 A_chord is taken as det[q0, q1, q2], the same for small triangles but zero for
// three points on a great circle, whose chord triangle is large: so the energy is a barrier against every
// way a spherical triangle dies. Infinite where the face is not spherical_positive() (libshared/spherical_positive.h), tested
// on the same determinant in squares.
inline double face_energy(const P& q0, const P& q1, const P& q2, const RingFace& f) {
  P d01 = q1 - q0, d02 = q2 - q0, d12 = q2 - q1;
  double det = dot(q0, cross(d01, d02));
  double twice_chord = det * det;
  if (!(det > 0) || !(twice_chord > kSphericalMinSine * kSphericalMinSine * dot(d01, d01) * dot(d02, d02))) return kInfinity;
  double sum = dot(d01, d02) * f.e0 - dot(d01, d12) * f.e1 + dot(d02, d12) * f.e2;
  if (!f.l4) return f.half_area * sum / twice_chord;
  double squared = sum / twice_chord;
  return 0.5 * f.half_area * squared * squared;
}

// The gradient of face_energy with respect to q0 (in space; the caller projects it onto the sphere).
inline P face_gradient(const P& q0, const P& q1, const P& q2, const RingFace& f) {
  P d01 = q1 - q0, d02 = q2 - q0, d12 = q2 - q1;
  double det = dot(q0, cross(d01, d02));
  double twice_chord = det * det;
  double sum = dot(d01, d02) * f.e0 - dot(d01, d12) * f.e1 + dot(d02, d12) * f.e2;
  P dsum = (f.e1 - f.e2) * d12 - f.e0 * (d01 + d02);
  P dtwice = (2.0 * det) * cross(q1, q2);
  double outer = f.l4 ? sum / twice_chord : 1.0;
  return (outer * f.half_area / (twice_chord * twice_chord)) * (twice_chord * dsum - sum * dtwice);
}

class VertexEnergy {
public:
  // The 1-rings of the vertices the faces use, with what the energy needs of each face.
  VertexEnergy(const std::vector<Triangle>& faces, const VertexRings& rings, const std::vector<Vec3>& points,
               const std::vector<double>& vertex_area, const std::vector<Vec3>& normals,
               const std::vector<Vec3>& sphere, const StretchOptions& options)
      : offset_(rings.offset), ring_(rings.incident.size()), sphere_(sphere) {
    parallel_for(sphere.size(), [&](std::size_t v) {
      for (int k = offset_[v]; k < offset_[v + 1]; ++k) {
        const Triangle& t = faces[rings.incident[k]];
        double area = 0;
        if (options.own_area)
          area = 0.5 * OpenMesh::cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]).norm();
        else
          for (int u : t) area += vertex_area[u] / (offset_[u + 1] - offset_[u]);
        std::array<double, 3> e = target_edges(t, points, normals, options.normal_length, area);
        int c = t[0] == static_cast<int>(v) ? 0 : t[1] == static_cast<int>(v) ? 1 : 2;
        ring_[k] = {t[(c + 1) % 3], t[(c + 2) % 3], 0.5 * area, e[c], e[(c + 1) % 3], e[(c + 2) % 3],
                    options.norm == 4};
      }
    });
  }

  // The 1-ring's energy with vertex v at p (a unit vector).
  double operator()(int v, const P& p) const {
    double e = 0;
    for (int k = offset_[v]; k < offset_[v + 1] && e < kInfinity; ++k) {
      const RingFace& f = ring_[k];
      e += face_energy(p, load(sphere_[f.next]), load(sphere_[f.previous]), f);
    }
    return e;
  }

  // Its gradient at v's own position, in the tangent plane there.
  P gradient(int v) const {
    const P p = load(sphere_[v]);
    P g{0, 0, 0};
    for (int k = offset_[v]; k < offset_[v + 1]; ++k) {
      const RingFace& f = ring_[k];
      g = g + face_gradient(p, load(sphere_[f.next]), load(sphere_[f.previous]), f);
    }
    return g - dot(g, p) * p;
  }

  // The distance to the nearest ring neighbour: the scale of the moves vertex v can make.
  double ring_size(int v) const {
    const P p = load(sphere_[v]);
    double r2 = kInfinity;
    for (int k = offset_[v]; k < offset_[v + 1]; ++k) {
      P d = load(sphere_[ring_[k].next]) - p;
      r2 = std::min(r2, dot(d, d));
    }
    return std::sqrt(r2);
  }

  // How far v can go from s along the tangent d before a face of its ring turns over: the largest t with
  // det[s + t d, a, b] > 0 for every ring edge (a, b).
  double reach(int v, const P& s, const P& d) const {
    double t = kInfinity;
    for (int k = offset_[v]; k < offset_[v + 1]; ++k) {
      P n = cross(load(sphere_[ring_[k].next]), load(sphere_[ring_[k].previous]));
      double nd = dot(n, d);
      if (nd < 0) t = std::min(t, dot(n, s) / -nd);
    }
    return t;
  }

private:
  const std::vector<int>& offset_;
  std::vector<RingFace> ring_;
  const std::vector<Vec3>& sphere_;
};

// One step of vertex v down the energy's gradient: a line search from half the way to the kernel's
// boundary (at least half the ring's size), halving until the energy drops, refined by the parabola through
// the last two tries. Starting from the kernel rather than the nearest neighbour lets a vertex beside a
// marching-cubes sliver's short edge travel as far as its ring allows. Returns how far the vertex moved
// relative to its ring's size.
double relax(int v, std::vector<Vec3>& sphere, const VertexEnergy& energy) {
  const P s = load(sphere[v]);
  double r = energy.ring_size(v);
  if (!(r > 0) || r == kInfinity) return 0;
  const double e0 = energy(v, s);
  if (e0 == kInfinity) return 0;
  P down = energy.gradient(v);
  double g = std::sqrt(dot(down, down));
  if (!(g > 0) || !std::isfinite(g)) return 0;
  down = (-1.0 / g) * down;

  // A tangent step beyond 2 reaches past the hemisphere: no ring is that large.
  double step = std::max(0.5 * r, 0.5 * std::min(energy.reach(v, s, down), 2.0));
  double e_step = energy(v, along(s, down, step));
  for (int k = 0; k < 30 && !(e_step < e0); ++k) {
    step *= 0.5;
    e_step = energy(v, along(s, down, step));
  }
  if (!(e_step < e0)) return 0;
  // The parabola through (0, e0), (step / 2, e_half), (step, e_step).
  double e_half = energy(v, along(s, down, 0.5 * step));
  double best = step, e_best = e_step;
  if (e_half < e_best) {
    best = 0.5 * step;
    e_best = e_half;
  }
  double curvature = e0 - 2 * e_half + e_step;
  if (curvature > 0) {
    double t = 0.5 * step * (0.5 + (e0 - e_half) / curvature);
    t = std::clamp(t, 0.0, 2 * step);
    double e_t = energy(v, along(s, down, t));
    if (e_t < e_best) {
      best = t;
      e_best = e_t;
    }
  }
  P q = along(s, down, best);
  sphere[v] = Vec3(q.x, q.y, q.z);
  return best / r;
}

} // namespace

int optimise_stretch(const std::vector<Triangle>& faces, const std::vector<Vec3>& points,
                     const std::vector<double>& vertex_area, const std::vector<Vec3>& normals,
                     std::vector<Vec3>& sphere, const StretchOptions& options) {
  VertexRings rings = vertex_rings(faces, sphere.size());
  VertexEnergy energy(faces, rings, points, vertex_area, normals, sphere, options);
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
