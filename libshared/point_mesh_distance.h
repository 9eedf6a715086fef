#pragma once
// Exact distances from points to a triangle mesh: the closest point on each candidate triangle, with the
// candidates found through an axis-aligned bounding-box tree over the triangles, so that a query costs
// about log F triangle tests instead of a scan of all F. gv-diff's surface distances, gv-mc's accuracy
// figures against ground truth and gv-remesh's projections use it.
//
//   PointMeshDistance surface(V, F);        // V: #V×3 positions, F: #F×3 vertex indices (any orientation)
//   auto c = surface.closest(p);           // c.squared_distance, c.face (row of F), c.point
//   auto all = surface.closest(Q);         // Q: #Q×3 points, one Closest per row, on --threads workers
//
// Degenerate triangles (zero area, coincident corners) are measured as their edges. The answer for a point
// does not depend on the thread count; where several triangles are equally close, the one reported is the
// same on every run.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace gv {

class PointMeshDistance {
public:
  struct Closest {
    double squared_distance = 0; // +inf when the mesh has no triangles
    long face = -1;              // row of F that holds the closest point, −1 when there is none
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };

  // Throws std::invalid_argument when F names a vertex outside V.
  PointMeshDistance(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

  Closest closest(const Eigen::Vector3d& p) const;
  std::vector<Closest> closest(const Eigen::MatrixX3d& Q) const;

  long triangles() const { return static_cast<long>(corners_.size()); }

private:
  struct Node {
    Eigen::Vector3d lo, hi;
    std::uint32_t first = 0, count = 0; // a leaf: triangles [first, first + count)
    std::uint32_t right = 0;            // an inner node: children at this + 1 and right
  };
  struct Corners {
    Eigen::Vector3d a, b, c;
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<Eigen::Vector3d>& centroids);

  std::vector<Corners> corners_; // in tree order
  std::vector<long> face_;       // row of F of each entry of corners_
  std::vector<Node> nodes_;
};

} // namespace gv
