#pragma once
// The targets within a radius of a point of the sphere, found through a uniform grid of cubic cells over
// [−1, 1]³ of half the radius, so that a query reads the 5×5×5 cells around its point. The
// Gaussian of the correspondence step is cut at 3T (e^−9 of its peak), and T shrinks with the level,
// so each level builds its own index over its own targets.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace gv::match {

class TargetIndex {
public:
  // `points`: unit directions; `radius`: the largest query radius.
  TargetIndex(const std::vector<Eigen::Vector3d>& points, double radius);

  // Calls f(j) for every point j with |points[j] − p|² < radius², in increasing j within each cell and
  // the cells in a fixed order: the same sequence on every run.
  template <class F> void near(const Eigen::Vector3d& p, double radius, F&& f) const {
    const double r2 = radius * radius;
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = cell(p[k]);
    for (int x = std::max(c[0] - 2, 0); x <= std::min(c[0] + 2, cells_ - 1); ++x)
      for (int y = std::max(c[1] - 2, 0); y <= std::min(c[1] + 2, cells_ - 1); ++y)
        for (int z = std::max(c[2] - 2, 0); z <= std::min(c[2] + 2, cells_ - 1); ++z) {
          const std::size_t key = (static_cast<std::size_t>(x) * cells_ + y) * cells_ + z;
          for (std::uint32_t i = start_[key]; i < start_[key + 1]; ++i) {
            const std::uint32_t j = items_[i];
            if ((points_[j] - p).squaredNorm() < r2) f(static_cast<int>(j));
          }
        }
  }

private:
  int cell(double x) const;
  std::vector<Eigen::Vector3d> points_;
  int cells_ = 1;
  double size_ = 2;
  std::vector<std::uint32_t> start_, items_;
};

} // namespace gv::match
