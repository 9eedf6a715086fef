#pragma once
// What the reconstruction benchmark programs share: their output rows ("name<TAB>value<TAB>unit"), a
// wall and CPU clock (the machine may be shared, so CPU time is reported beside wall time), meshes read
// as flat arrays, and points spread evenly by area over a mesh.
#include "formats/mesh.h"
#include "libshared/mesh_arrays.h"

#include <Eigen/Geometry>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace gv::bench {

inline void row(const std::string& name, double value, const char* unit) {
  std::printf("%s\t%.6g\t%s\n", name.c_str(), value, unit);
}

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_seconds();
  static double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  double wall_seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(); }
  double cpu_used() const { return cpu_seconds() - cpu; }
  void report(const std::string& name) const {
    row(name + "_wall", wall_seconds(), "s");
    row(name + "_cpu", cpu_used(), "s");
  }
};

inline double surface_area(const MeshArrays& t) {
  double total = 0;
  for (Eigen::Index f = 0; f < t.F.rows(); ++f) {
    const Eigen::Vector3d a = t.V.row(t.F(f, 0)), b = t.V.row(t.F(f, 1)), c = t.V.row(t.F(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
  }
  return total;
}

// n points spread by area (a fixed seed, so every run measures the same points): vertices alone would
// weigh the finely tessellated parts of a surface more than the coarse ones.
inline Eigen::MatrixX3d area_samples(const MeshArrays& t, int n) {
  std::vector<double> cumulative(static_cast<std::size_t>(t.F.rows()));
  double total = 0;
  for (Eigen::Index f = 0; f < t.F.rows(); ++f) {
    const Eigen::Vector3d a = t.V.row(t.F(f, 0)), b = t.V.row(t.F(f, 1)), c = t.V.row(t.F(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[static_cast<std::size_t>(f)] = total;
  }
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> unit(0, 1);
  Eigen::MatrixX3d Q(n, 3);
  for (int i = 0; i < n; ++i) {
    const auto f = std::lower_bound(cumulative.begin(), cumulative.end(), unit(random) * total) - cumulative.begin();
    const Eigen::Index face = std::min<Eigen::Index>(f, t.F.rows() - 1);
    double u = unit(random), v = unit(random);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d a = t.V.row(t.F(face, 0)), b = t.V.row(t.F(face, 1)), c = t.V.row(t.F(face, 2));
    Q.row(i) = (a + u * (b - a) + v * (c - a)).transpose();
  }
  return Q;
}

} // namespace gv::bench
