#pragma once
// Point location on a spherical triangle mesh: which triangle of the embedding holds a direction, and
// where inside it. The index is a grid over each face of the cube map of directions; the gnomonic
// projection onto a cube face maps great arcs to straight lines, so a triangle's cells are the box of its
// projected corners. A query tests only the triangles of its cell, or, given a triangle near the answer
// (the previous query's), walks from it across the edges that d lies beyond.
//
//   SphereLocator locator(S, F);   // S: #V unit directions, F: #F triangles, counter-clockwise from outside
//   auto hit = locator.locate(d);  // hit.face (row of F), hit.weights (barycentric, sum 1, each ≥ 0)
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace gv {

class SphereLocator {
public:
  struct Hit {
    long face = -1;
    Eigen::Vector3d weights = Eigen::Vector3d::Zero();
  };

  SphereLocator(const std::vector<Eigen::Vector3d>& sphere, const std::vector<std::array<int, 3>>& faces);

  // The triangle whose central projection holds d (any non-zero vector), with the barycentric weights of
  // the ray through d on the triangle's plane. On a shared edge or vertex the triangle with the largest
  // smallest weight wins, so that the answer is the same on every run. `hint`, a face to walk from, makes
  // a query next to the previous one cheap; the answer is the same with any hint or none.
  Hit locate(const Eigen::Vector3d& d, long hint = -1) const;

private:
  // Weights of d in face f, unnormalised sum in `sum` (≤ 0 when f faces away from d).
  Eigen::Vector3d weights(long f, const Eigen::Vector3d& d, double& sum) const;
  std::size_t cell(const Eigen::Vector3d& d) const;

  // Per triangle a b c: b × c, c × a, a × b, side by side, so that a query reads one triangle from one
  // place in memory rather than its three corners from wherever the vertices lie.
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals_;
  // Per triangle, the triangle across the edge opposite each corner (−1 where there is none).
  std::vector<std::array<std::int32_t, 3>> across_;
  int cells_ = 1;                   // per side of each cube face
  std::vector<std::uint32_t> start_; // 6·cells²+1 offsets into items_
  std::vector<std::uint32_t> items_;
};

} // namespace gv
