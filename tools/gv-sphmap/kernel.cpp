#include "tools/gv-sphmap/kernel.h"

#include <algorithm>
#include <limits>

namespace gv::sphmap {

bool in_kernel(const Vec3& p, const std::vector<RingEdge>& ring) {
  for (auto& [a, b] : ring)
    if (!(orientation(p, a, b) > kMinOrientation)) return false;
  return true;
}

namespace {

// The largest t for which q + t·d stays inside every half-space n · x > 0 that q satisfies.
double reach(const Vec3& q, const Vec3& d, const std::vector<Vec3>& normals) {
  double t = std::numeric_limits<double>::infinity();
  for (auto& n : normals) {
    double dn = dot(d, n);
    if (dn < 0) t = std::min(t, dot(q, n) / -dn);
  }
  return t;
}

} // namespace

Vec3 split_position(const Vec3& anchor, const std::vector<RingEdge>& ring) {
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

} // namespace gv::sphmap
