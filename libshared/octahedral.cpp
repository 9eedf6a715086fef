#include "libshared/octahedral.h"

#include <cmath>

namespace gv {

Eigen::Vector3d octahedral_direction(double row, double col, int N) {
  double u = -1.0 + 2.0 * col / (N - 1), v = -1.0 + 2.0 * row / (N - 1);
  double au = std::abs(u), av = std::abs(v);
  Eigen::Vector3d p;
  if (au + av <= 1.0) {
    p = {u, v, 1.0 - au - av};
  } else {
    // The lower hemisphere folds outwards over the diamond's edges onto the square's corners.
    p = {std::copysign(1.0 - av, u), std::copysign(1.0 - au, v), 1.0 - au - av};
  }
  return p.normalized();
}

Eigen::Vector2d octahedral_pixel(const Eigen::Vector3d& direction, int N) {
  Eigen::Vector3d p = direction / direction.lpNorm<1>();
  double u = p.x(), v = p.y();
  if (p.z() < 0) {
    u = std::copysign(1.0 - std::abs(p.y()), p.x());
    v = std::copysign(1.0 - std::abs(p.x()), p.y());
  }
  double scale = 0.5 * (N - 1);
  return {(v + 1.0) * scale, (u + 1.0) * scale};
}

std::array<int, 2> octahedral_wrap(int row, int col, int N) {
  int last = N - 1;
  // Each fold is the half-turn about the midpoint of the edge crossed; past a corner both apply, and in
  // either order they give the same pixel.
  if (row < 0) {
    row = -row;
    col = last - col;
  } else if (row > last) {
    row = 2 * last - row;
    col = last - col;
  }
  if (col < 0) {
    col = -col;
    row = last - row;
  } else if (col > last) {
    col = 2 * last - col;
    row = last - row;
  }
  return {row, col};
}

int octahedral_mirror(int index, int N) {
  int last = N - 1, row = index / N, col = index % N;
  // A corner is paired with the other corner of its row, so that the mirror is an involution; the
  // four corners are all one point.
  if (row == 0 || row == last) return row * N + (last - col);
  if (col == 0 || col == last) return (last - row) * N + col;
  return index;
}

std::vector<std::array<int, 3>> octahedral_triangles(int N) {
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(2 * static_cast<std::size_t>(N - 1) * (N - 1));
  int half = (N - 1) / 2;
  for (int r = 0; r + 1 < N; ++r) {
    for (int c = 0; c + 1 < N; ++c) {
      int a = r * N + c, b = a + 1, d = a + N, e = d + 1; // a b / d e
      // Quadrants (+u, +v) and (−u, −v) hold diamond edges running along the anti-diagonal.
      bool anti = (r >= half) == (c >= half);
      if (anti) {
        triangles.push_back({a, b, d});
        triangles.push_back({b, e, d});
      } else {
        triangles.push_back({a, b, e});
        triangles.push_back({a, e, d});
      }
    }
  }
  return triangles;
}

} // namespace gv
