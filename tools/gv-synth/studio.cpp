#include "tools/gv-synth/studio.h"

#include "tools/gv-synth/noise.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <limits>

namespace gv::synth {

namespace {

using Eigen::Vector3d;

Camera look_at(const std::string& name, int width, int height, double k1, const Vector3d& centre,
               const Vector3d& target) {
  Camera c;
  c.name = name;
  c.width = width;
  c.height = height;
  double f = 0.9 * width;
  c.K << f, 0, (width - 1) / 2.0, 0, f, (height - 1) / 2.0, 0, 0, 1;
  c.dist(0) = k1;
  Vector3d z = (target - centre).normalized();
  Vector3d x = z.cross(Vector3d::UnitZ()).normalized();
  Vector3d y = z.cross(x);
  c.R.row(0) = x;
  c.R.row(1) = y;
  c.R.row(2) = z;
  c.t = -c.R * centre;
  return c;
}

} // namespace

Rig studio_rig(int n, int width, int height, double k1) {
  Rig rig;
  int high = n / 5, ring = n - high;
  for (int i = 0; i < n; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "cam%02d", i);
    Vector3d centre, target;
    if (i < ring) {
      double a = 2 * M_PI * (i + 0.5) / ring;
      centre = Vector3d(4.2 * std::cos(a), 3.4 * std::sin(a), 1.9);
      target = Vector3d(0, 0, 0.95);
    } else {
      double a = 2 * M_PI * (i - ring + 0.25) / high;
      centre = Vector3d(3.2 * std::cos(a), 2.6 * std::sin(a), 3.2);
      target = Vector3d(0, 0, 0.8);
    }
    rig.cameras.push_back(look_at(name, width, height, k1, centre, target));
  }
  return rig;
}

Backdrop make_backdrop(const Camera& camera) {
  const double radius = 6;
  const Vector3d wall(0.10, 0.18, 0.62), floor(0.11, 0.2, 0.55);
  Backdrop b;
  b.colour.create(camera.height, camera.width, CV_32FC3);
  b.floor.create(camera.height, camera.width, CV_32FC2);
  Vector3d C = camera.centre();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      Vector3d r = camera.ray(Eigen::Vector2d(x, y));
      Vector3d colour;
      cv::Vec2f at(nan, nan);
      double t_floor = r.z() < 0 ? -C.z() / r.z() : -1;
      Vector3d p = C + t_floor * r;
      if (t_floor > 0 && p.head<2>().norm() < radius) {
        // Lit from above the middle, falling off towards the walls, with blotches of uneven cloth.
        double light = 0.7 + 0.3 * std::exp(-p.head<2>().squaredNorm() / 10) +
                       0.05 * value_noise(Vector3d(p.x() / 0.8, p.y() / 0.8, 0), 77);
        colour = light * floor;
        at = cv::Vec2f(float(p.x()), float(p.y()));
      } else {
        // The cylindrical backdrop: where |C_xy + t r_xy| = radius.
        Eigen::Vector2d c = C.head<2>(), d = r.head<2>();
        double A = d.squaredNorm(), B = 2 * c.dot(d), Cc = c.squaredNorm() - radius * radius;
        double t = A > 0 ? (-B + std::sqrt(std::max(0.0, B * B - 4 * A * Cc))) / (2 * A) : 1e3;
        Vector3d q = C + t * r;
        double angle = std::atan2(q.y(), q.x());
        double light = (0.65 + 0.35 * std::exp(-(q.z() - 1.6) * (q.z() - 1.6) / 3)) * (0.92 + 0.08 * std::cos(3 * angle)) +
                       0.04 * value_noise(Vector3d(angle * 3, q.z() / 0.7, 0), 78);
        colour = light * wall;
      }
      b.colour.at<cv::Vec3f>(y, x) = cv::Vec3f(float(colour.x()), float(colour.y()), float(colour.z()));
      b.floor.at<cv::Vec2f>(y, x) = at;
    }
  return b;
}

} // namespace gv::synth
