#include "libshared/point_mesh_distance.h"

#include "libshared/parallel_for.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace gv {
namespace {

// Few enough that a leaf's triangles share a cache line or two, many enough that the tree stays shallow.
constexpr std::uint32_t kLeafSize = 4;

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Vector3d ab = b - a;
  double length2 = ab.squaredNorm();
  if (length2 == 0) return a;
  double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + t * ab;
}

// Ericson, "Real-Time Collision Detection", 5.1.5: the Voronoi region of p decides between a corner, an
// edge and the face. Every division is by a squared edge length or the squared doubled area, which the
// degenerate case below rules out being zero.
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  Eigen::Vector3d ab = b - a, ac = c - a;
  if (ab.cross(ac).squaredNorm() == 0) {
    std::array<Eigen::Vector3d, 3> q = {closest_on_segment(p, a, b), closest_on_segment(p, b, c),
                                        closest_on_segment(p, c, a)};
    auto nearer = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
      return (p - x).squaredNorm() < (p - y).squaredNorm();
    };
    return *std::min_element(q.begin(), q.end(), nearer);
  }
  Eigen::Vector3d ap = p - a;
  double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  Eigen::Vector3d bp = p - b;
  double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  Eigen::Vector3d cp = p - c;
  double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double squared_distance_to_box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Eigen::Vector3d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return outside.squaredNorm();
}

} // namespace

PointMeshDistance::PointMeshDistance(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  const long n = F.rows();
  corners_.resize(static_cast<std::size_t>(n));
  face_.resize(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> centroids(static_cast<std::size_t>(n));
  for (long f = 0; f < n; ++f) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw std::invalid_argument("face " + std::to_string(f) + " names vertex " + std::to_string(F(f, k)) +
                                    " of " + std::to_string(V.rows()));
    auto& t = corners_[static_cast<std::size_t>(f)];
    t = {V.row(F(f, 0)).transpose(), V.row(F(f, 1)).transpose(), V.row(F(f, 2)).transpose()};
    centroids[static_cast<std::size_t>(f)] = (t.a + t.b + t.c) / 3;
    face_[static_cast<std::size_t>(f)] = f;
  }
  if (n == 0) return;
  nodes_.reserve(static_cast<std::size_t>(2 * n / kLeafSize + 1));
  build(0, static_cast<std::uint32_t>(n), centroids);
  std::vector<Corners> ordered(corners_.size());
  for (std::size_t i = 0; i < face_.size(); ++i) ordered[i] = corners_[static_cast<std::size_t>(face_[i])];
  corners_ = std::move(ordered);
}

// Splits at the median centroid along the widest axis of the centroids' box: balanced whatever the
// triangle sizes, and deterministic because ties are broken by face index.
std::uint32_t PointMeshDistance::build(std::uint32_t first, std::uint32_t count,
                                       std::vector<Eigen::Vector3d>& centroids) {
  auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Eigen::Vector3d clo = lo, chi = hi;
  for (std::uint32_t i = first; i < first + count; ++i) {
    auto f = static_cast<std::size_t>(face_[i]);
    const auto& t = corners_[f];
    lo = lo.cwiseMin(t.a).cwiseMin(t.b).cwiseMin(t.c);
    hi = hi.cwiseMax(t.a).cwiseMax(t.b).cwiseMax(t.c);
    clo = clo.cwiseMin(centroids[f]);
    chi = chi.cwiseMax(centroids[f]);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis;
  (chi - clo).maxCoeff(&axis);
  auto begin = face_.begin() + first, middle = begin + count / 2, end = begin + count;
  std::nth_element(begin, middle, end, [&](long x, long y) {
    double cx = centroids[static_cast<std::size_t>(x)][axis], cy = centroids[static_cast<std::size_t>(y)][axis];
    return cx < cy || (cx == cy && x < y);
  });
  build(first, count / 2, centroids);
  std::uint32_t right = build(first + count / 2, count - count / 2, centroids);
  nodes_[index].right = right;
  return index;
}

PointMeshDistance::Closest PointMeshDistance::closest(const Eigen::Vector3d& p) const {
  Closest best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  // Depth is about log2(F / kLeafSize), far below 64 for any mesh that fits in memory.
  std::array<std::uint32_t, 64> stack;
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (squared_distance_to_box(p, node.lo, node.hi) >= best.squared_distance) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const auto& t = corners_[i];
        Eigen::Vector3d q = closest_on_triangle(p, t.a, t.b, t.c);
        double d = (p - q).squaredNorm();
        if (d < best.squared_distance) best = {d, face_[i], q};
      }
      continue;
    }
    // Visit the nearer child first (pushed last) so that the other is more often pruned.
    auto left = static_cast<std::uint32_t>(&node - nodes_.data()) + 1, right = node.right;
    double dl = squared_distance_to_box(p, nodes_[left].lo, nodes_[left].hi);
    double dr = squared_distance_to_box(p, nodes_[right].lo, nodes_[right].hi);
    if (dl < dr) std::swap(left, right);
    stack[top++] = left;
    stack[top++] = right;
  }
  return best;
}

std::vector<PointMeshDistance::Closest> PointMeshDistance::closest(const Eigen::MatrixX3d& Q) const {
  std::vector<Closest> result(static_cast<std::size_t>(Q.rows()));
  parallel_for(result.size(), [&](std::size_t i) {
    result[i] = closest(Eigen::Vector3d(Q.row(static_cast<long>(i)).transpose()));
  });
  return result;
}

} // namespace gv
