#include "tools/gv-sphmap/map_quality.h"

#include "libshared/spherical_area.h"
#include "tools/gv-sphmap/density.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv::sphmap {
namespace {

// Σ (Γ² + γ²) / 2 of the affine map from the flat triangle s to the surface triangle p: the squared L2
// stretch of Sander et al., computed in a frame of the flat triangle's plane.
double squared_stretch(const Vec3 (&s)[3], const Vec3 (&p)[3]) {
  Vec3 e1 = s[1] - s[0], e2 = s[2] - s[0];
  Vec3 u = e1.normalized();
  Vec3 n = cross(e1, e2);
  Vec3 w = cross(n, e1).normalized();
  double x1 = e1.norm(), x2 = dot(e2, u), y2 = dot(e2, w);
  double twice_area = x1 * y2;
  if (!(twice_area > 0)) return std::numeric_limits<double>::infinity();
  // Columns of the Jacobian: derivatives of the surface point along the frame's two axes.
  Vec3 q1 = p[1] - p[0], q2 = p[2] - p[0];
  Vec3 ds = q1 / x1;
  Vec3 dt = (q2 - x2 * ds) / y2;
  return 0.5 * (dot(ds, ds) + dot(dt, dt));
}

} // namespace

MapQuality map_quality(const Mesh& mesh, const std::vector<Vec3>& sphere) {
  MapQuality q;
  std::vector<Triangle> faces;
  faces.reserve(mesh.n_faces());
  double stretch_sum = 0, surface_total = 0, domain_total = 0;
  q.min_area = std::numeric_limits<double>::infinity();
  for (auto f : mesh.faces()) {
    Triangle t{};
    Vec3 s[3], p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      t[k] = v.idx();
      s[k] = sphere[v.idx()];
      p[k] = mesh.point(v);
      ++k;
    }
    faces.push_back(t);
    q.min_area = std::min(q.min_area, spherical_area(s[0], s[1], s[2]));
    double surface = 0.5 * cross(p[1] - p[0], p[2] - p[0]).norm();
    surface_total += surface;
    domain_total += 0.5 * cross(s[1] - s[0], s[2] - s[0]).norm();
    stretch_sum += surface * squared_stretch(s, p);
  }
  q.embedding = sphere_embedding(sphere, faces);
  q.l2_stretch = std::sqrt(stretch_sum / surface_total * domain_total / surface_total);

  std::vector<double> d = sampling_density(faces, sphere);
  double lo = std::numeric_limits<double>::infinity(), hi = 0, sum = 0, sum2 = 0;
  long n = 0;
  for (double x : d) {
    if (!(x > 0)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    sum += x;
    sum2 += x * x;
    ++n;
  }
  if (n > 0) {
    double mean = sum / n;
    q.density_ratio = hi / lo;
    q.density_cv = std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
  }
  return q;
}

} // namespace gv::sphmap
