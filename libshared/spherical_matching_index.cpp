#include "libshared/spherical_matching_index.h"

#include <algorithm>
#include <cmath>

namespace gv::match {

TargetIndex::TargetIndex(const std::vector<Eigen::Vector3d>& points, double radius) : points_(points) {
  cells_ = std::max(1, std::min(256, static_cast<int>(std::floor(4.0 / std::max(radius, 1e-9)))));
  size_ = 2.0 / cells_;
  const std::size_t count = static_cast<std::size_t>(cells_) * cells_ * cells_;
  std::vector<std::size_t> key(points.size());
  start_.assign(count + 1, 0);
  for (std::size_t j = 0; j < points.size(); ++j) {
    key[j] = (static_cast<std::size_t>(cell(points[j].x())) * cells_ + cell(points[j].y())) * cells_ + cell(points[j].z());
    ++start_[key[j] + 1];
  }
  for (std::size_t k = 0; k < count; ++k) start_[k + 1] += start_[k];
  items_.resize(points.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t j = 0; j < points.size(); ++j) items_[fill[key[j]]++] = static_cast<std::uint32_t>(j);
}

int TargetIndex::cell(double x) const {
  return std::clamp(static_cast<int>(std::floor((x + 1.0) / size_)), 0, cells_ - 1);
}

} // namespace gv::match
