// gv-testgen gim N T OUT.exr: the synthetic moving surface at time T (seconds): an ellipsoid of a
// person's proportions that breathes, walks along +x and carries two bumps sliding over it, sampled in
// the octahedral layout with exact normals and a colour pattern that moves with the surface.
#include "tests/testgen/testgen.h"

#include "formats/geometry_image.h"
#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <string>

namespace {

constexpr double pi = std::numbers::pi;

Eigen::Vector3d surface(const Eigen::Vector3d& d, double t) {
  double breath = 1.0 + 0.03 * std::sin(2 * pi * 0.5 * t);
  Eigen::Vector3d axes(0.25, 0.18, 0.85);
  Eigen::Vector3d bump[2] = {
      Eigen::Vector3d(std::cos(pi * t), std::sin(pi * t), 0.3).normalized(),
      Eigen::Vector3d(-0.2, std::cos(0.7 * pi * t), std::sin(0.7 * pi * t)).normalized()};
  double r = breath;
  for (const auto& b : bump) r += 0.12 * std::exp(-(d - b).squaredNorm() / 0.08);
  return Eigen::Vector3d(0.4 * t, 0.0, 0.95) + r * axes.cwiseProduct(d);
}

// The outward normal from the surface's derivatives along two tangents of the sphere at d.
Eigen::Vector3d normal(const Eigen::Vector3d& d, double t) {
  Eigen::Vector3d a = d.unitOrthogonal(), b = d.cross(a);
  const double h = 1e-5;
  auto at = [&](const Eigen::Vector3d& e) { return surface((d + h * e).normalized(), t); };
  Eigen::Vector3d n = (at(a) - at(-a)).cross(at(b) - at(-b));
  return n.normalized();
}

Eigen::Vector3d colour(const Eigen::Vector3d& d, double t) {
  double latitude = std::asin(std::clamp(d.z(), -1.0, 1.0)), longitude = std::atan2(d.y(), d.x());
  double stripes = 0.5 + 0.5 * std::sin(8 * latitude);
  bool check = (static_cast<int>(std::floor(6 * (longitude + pi) / pi + t)) % 2) == 0;
  return {0.2 + 0.7 * stripes, check ? 0.8 : 0.25, 0.5 + 0.4 * std::cos(3 * longitude)};
}

GV_TESTGEN("gim", "N T OUT.exr", [](const std::vector<std::string>& args) {
  if (args.size() != 3) throw gv::UsageError("gim N T OUT.exr");
  int N = 0;
  double t = 0;
  try {
    N = std::stoi(args[0]);
    t = std::stod(args[1]);
  } catch (const std::exception&) {
    throw gv::UsageError("gim: N and T must be numbers");
  }
  gv::GeometryImage g;
  g.size = N;
  for (int row = 0; row < N; ++row)
    for (int col = 0; col < N; ++col) {
      Eigen::Vector3d d = gv::octahedral_direction(row, col, N);
      g.position.push_back(surface(d, t).cast<float>());
      g.normal.push_back(normal(d, t).cast<float>());
      g.colour.push_back(colour(d, t).cast<float>());
    }
  // Mirrored border pixels are one point: give them the very same bits.
  for (int i = 0; i < N * N; ++i) {
    int m = gv::octahedral_mirror(i, N);
    if (m < i) {
      g.position[i] = g.position[m];
      g.normal[i] = g.normal[m];
      g.colour[i] = g.colour[m];
    }
  }
  for (int i : {N - 1, (N - 1) * N, N * N - 1}) {
    g.position[i] = g.position[0];
    g.normal[i] = g.normal[0];
    g.colour[i] = g.colour[0];
  }
  gv::write_geometry_image(g, args[2]);
  return 0;
});

} // namespace
