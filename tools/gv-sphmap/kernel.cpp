#include "tools/gv-sphmap/kernel.h"

#include "libshared/spherical_positive.h"

#include <algorithm>
#include <array>
#include <limits>

namespace gv::sphmap {

bool in_kernel(const Vec3& p, const std::vector<RingEdge>& ring) {
  for (auto& [a, b] : ring)
    if (!spherical_positive(p, a, b)) return false;
  return true;
}

namespace {

using Point = std::array<double, 2>;

// Left of the directed line a → b (positive when p, a, b turn counter-clockwise).
double side(const Point& p, const Point& a, const Point& b) {
  return (a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0]);
}

// Keeps the part of the convex polygon left of a → b (Sutherland–Hodgman against one half-plane).
std::vector<Point> clip(const std::vector<Point>& polygon, const Point& a, const Point& b) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& p = polygon[i];
    const Point& q = polygon[(i + 1) % polygon.size()];
    double sp = side(p, a, b), sq = side(q, a, b);
    if (sp >= 0) out.push_back(p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
      double t = sp / (sp - sq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  return out;
}

// The kernel's centroid through the gnomonic projection about the ring's centre c: x ↦ x / (x · c) − c
// in a frame (e1, e2) of the tangent plane at c, which keeps the ring's small coordinates exact.
bool kernel_centroid(const std::vector<RingEdge>& ring, Vec3& out) {
  Vec3 c(0, 0, 0);
  for (auto& e : ring) c += e.first;
  double len = c.norm();
  if (!(len > 0)) return false;
  c /= len;
  Vec3 e1 = std::abs(c[0]) < 0.9 ? cross(c, Vec3(1, 0, 0)) : cross(c, Vec3(0, 1, 0));
  e1.normalize();
  Vec3 e2 = cross(c, e1);
  std::vector<Point> a(ring.size()), b(ring.size());
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  auto project = [&](const Vec3& x, Point& p) {
    double h = dot(x, c);
    if (!(h > 0)) return false;
    Vec3 d = x / h - c;
    p = {dot(d, e1), dot(d, e2)};
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
    return true;
  };
  for (std::size_t k = 0; k < ring.size(); ++k)
    if (!project(ring[k].first, a[k]) || !project(ring[k].second, b[k])) return false;
  std::vector<Point> kernel = {{lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}};
  for (std::size_t k = 0; k < ring.size() && kernel.size() >= 3; ++k) kernel = clip(kernel, a[k], b[k]);
  if (kernel.size() < 3) return false;
  double area = 0, x = 0, y = 0;
  const Point& o = kernel[0];
  for (std::size_t i = 1; i + 1 < kernel.size(); ++i) {
    double w = side(o, kernel[i], kernel[i + 1]);
    area += w;
    x += w * (o[0] + kernel[i][0] + kernel[i + 1][0]);
    y += w * (o[1] + kernel[i][1] + kernel[i + 1][1]);
  }
  if (!(area > 0)) return false;
  out = (c + (x / (3 * area)) * e1 + (y / (3 * area)) * e2).normalized();
  return in_kernel(out, ring);
}

// The largest t for which q + t·d stays inside every half-space n · x > 0 that q satisfies.
double reach(const Vec3& q, const Vec3& d, const std::vector<Vec3>& normals) {
  double t = std::numeric_limits<double>::infinity();
  for (auto& n : normals) {
    double dn = dot(d, n);
    if (dn < 0) t = std::min(t, dot(q, n) / -dn);
  }
  return t;
}

Vec3 near_anchor(const Vec3& anchor, const std::vector<RingEdge>& ring) {
  std::vector<Vec3> normals;
  normals.reserve(ring.size());
  Vec3 towards(0, 0, 0), centroid(0, 0, 0);
  for (auto& [a, b] : ring) {
    Vec3 n = cross(a, b);
    double len = n.norm();
    if (len > 0) n /= len;
    normals.push_back(n);
    centroid += a;
    // The two faces that share the anchor bound the kernel by planes through it: step off the anchor
    // along the sum of their inward normals, which points into both half-spaces.
    if (a == anchor || b == anchor) towards += n;
  }
  towards -= dot(towards, anchor) * anchor;
  double len = towards.norm();
  if (!(len > 0)) return anchor;
  towards /= len;

  double t = std::min(1.0, 0.5 * reach(anchor, towards, normals));
  Vec3 q = (anchor + t * towards).normalized();
  for (int k = 0; k < 60 && !in_kernel(q, ring); ++k) {
    t *= 0.5;
    q = (anchor + t * towards).normalized();
  }
  if (!in_kernel(q, ring)) return anchor;

  double clen = centroid.norm();
  if (!(clen > 0)) return q;
  Vec3 d = centroid / clen - q;
  double s = std::min(1.0, 0.5 * reach(q, d, normals));
  Vec3 p = (q + s * d).normalized();
  return in_kernel(p, ring) ? p : q;
}

} // namespace

Vec3 split_position(const Vec3& anchor, const std::vector<RingEdge>& ring) {
  Vec3 p;
  if (kernel_centroid(ring, p)) return p;
  return near_anchor(anchor, ring);
}

} // namespace gv::sphmap
