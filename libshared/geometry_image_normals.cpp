#include "libshared/geometry_image_normals.h"

#include "libshared/octahedral.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace gv {

std::vector<Eigen::Vector3f> geometry_image_normals(const std::vector<Eigen::Vector3f>& position, int N) {
  std::size_t count = static_cast<std::size_t>(N) * N;
  std::vector<Eigen::Vector3d> sum(count, Eigen::Vector3d::Zero());
  for (const auto& t : octahedral_triangles(N)) {
    Eigen::Vector3d a = position[t[0]].cast<double>(), b = position[t[1]].cast<double>(),
                    c = position[t[2]].cast<double>();
    // The cross product's length is twice the area: the weighting comes free.
    Eigen::Vector3d n = (b - a).cross(c - a);
    for (int i : t) sum[i] += n;
  }

  // A border pixel's triangles lie on both sides of the seam: add its mirror's (and, for a corner,
  // all four corners') before normalising. Sums run in a fixed order so mirrors get identical bits.
  int last = N - 1;
  std::array<int, 4> corners{0, last, last * N, last * N + last};
  Eigen::Vector3d corner_sum = Eigen::Vector3d::Zero();
  for (int i : corners) corner_sum += sum[i];
  std::vector<Eigen::Vector3d> gathered = sum;
  for (std::size_t i = 0; i < count; ++i) {
    int m = octahedral_mirror(static_cast<int>(i), N);
    if (m != static_cast<int>(i)) {
      int lo = std::min<int>(i, m), hi = std::max<int>(i, m);
      gathered[i] = sum[lo] + sum[hi];
    }
  }
  for (int i : corners) gathered[i] = corner_sum;

  std::vector<Eigen::Vector3f> normal(count);
  for (std::size_t i = 0; i < count; ++i) {
    double length = gathered[i].norm();
    if (length > 0 && std::isfinite(length)) {
      normal[i] = (gathered[i] / length).cast<float>();
    } else {
      int row = static_cast<int>(i) / N, col = static_cast<int>(i) % N;
      normal[i] = octahedral_direction(row, col, N).cast<float>();
    }
  }
  return normal;
}

} // namespace gv
