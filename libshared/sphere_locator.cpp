#include "libshared/sphere_locator.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv {
namespace {

// A cube face: the axis k of the largest |component| and its sign.
int cube_face(const Eigen::Vector3d& d) {
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(d[j]) > std::abs(d[k])) k = j;
  return 2 * k + (d[k] < 0 ? 1 : 0);
}

// Gnomonic coordinates on face `face`, in [−1, 1]² for directions inside it.
Eigen::Vector2d gnomonic(const Eigen::Vector3d& d, int face) {
  int k = face / 2;
  double axis = std::abs(d[k]);
  return {d[(k + 1) % 3] / axis, d[(k + 2) % 3] / axis};
}

// For each triangle, the triangle across the edge opposite each corner: the one that holds the edge the
// other way round (a closed, consistently oriented mesh has exactly one); −1 where none does.
std::vector<std::array<std::int32_t, 3>> across_edges(const std::vector<std::array<int, 3>>& faces) {
  int vertices = 0;
  for (const auto& t : faces) vertices = std::max({vertices, t[0] + 1, t[1] + 1, t[2] + 1});
  // Directed edges grouped by their first vertex: (second vertex, face).
  std::vector<std::uint32_t> start(static_cast<std::size_t>(vertices) + 1, 0);
  for (const auto& t : faces)
    for (int v : t) ++start[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v + 1 < start.size(); ++v) start[v + 1] += start[v];
  std::vector<std::pair<int, std::int32_t>> edges(start.back());
  std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      edges[next[static_cast<std::size_t>(faces[f][k])]++] = {faces[f][(k + 1) % 3], static_cast<std::int32_t>(f)};
  std::vector<std::array<std::int32_t, 3>> across(faces.size(), {-1, -1, -1});
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int from = faces[f][(k + 1) % 3], to = faces[f][(k + 2) % 3];
      for (std::uint32_t i = start[static_cast<std::size_t>(to)]; i < start[static_cast<std::size_t>(to) + 1]; ++i)
        if (edges[i].first == from) across[f][static_cast<std::size_t>(k)] = edges[i].second;
    }
  return across;
}

} // namespace

SphereLocator::SphereLocator(const std::vector<Eigen::Vector3d>& sphere, const std::vector<std::array<int, 3>>& faces)
    : edge_normals_(faces.size()), across_(across_edges(faces)) {
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Eigen::Vector3d &a = sphere[faces[f][0]], &b = sphere[faces[f][1]], &c = sphere[faces[f][2]];
    edge_normals_[f] = {b.cross(c), c.cross(a), a.cross(b)};
  }
  // A cell for every four triangles or so over the six faces. A triangle takes its box of cells, and
  // gv-sphmap's triangles are long and thin where the map squeezes the surface, so finer cells would
  // fill the lists with boxes; a query seldom scans a cell anyway, it walks from its neighbour's answer.
  cells_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(faces.size()) / 24.0)), 1, 1024);
  const std::size_t per_face = static_cast<std::size_t>(cells_) * cells_;
  // A spherical triangle that reaches into a face's region (|x_k| ≥ |x|/√3 on its side) with a corner
  // behind the face's plane spans more than 35.26°: only such large triangles take a whole face.
  const double small_span = std::cos(35.0 * 3.14159265358979323846 / 180.0);
  const double slack = 1e-7;
  // Each triangle's box of cells on each cube face it reaches; the lists are filled in two passes over
  // the boxes (count, then place), in the order of the faces, so that a cell lists its triangles in
  // increasing order without a list per cell.
  struct Box {
    std::uint32_t f;
    int face, lo[2], hi[2];
  };
  std::vector<Box> boxes;
  boxes.reserve(faces.size() * 3 / 2);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    const Eigen::Vector3d a = sphere[t[0]], b = sphere[t[1]], c = sphere[t[2]];
    const double span = std::min({a.dot(b), b.dot(c), c.dot(a)});
    for (int face = 0; face < 6; ++face) {
      const int k = face / 2;
      const double sign = face % 2 ? -1.0 : 1.0;
      const double da = sign * a[k], db = sign * b[k], dc = sign * c[k];
      Box box{static_cast<std::uint32_t>(f), face, {0, 0}, {cells_ - 1, cells_ - 1}};
      if (da > 0 && db > 0 && dc > 0) {
        Eigen::Vector2d pa = gnomonic(a, face), pb = gnomonic(b, face), pc = gnomonic(c, face);
        Eigen::Vector2d bl = pa.cwiseMin(pb).cwiseMin(pc).array() - slack;
        Eigen::Vector2d tr = pa.cwiseMax(pb).cwiseMax(pc).array() + slack;
        if (bl.x() > 1 || bl.y() > 1 || tr.x() < -1 || tr.y() < -1) continue;
        for (int j = 0; j < 2; ++j) {
          box.lo[j] = std::clamp(static_cast<int>(std::floor((bl[j] + 1) * 0.5 * cells_)), 0, cells_ - 1);
          box.hi[j] = std::clamp(static_cast<int>(std::floor((tr[j] + 1) * 0.5 * cells_)), 0, cells_ - 1);
        }
      } else if (da <= 0 && db <= 0 && dc <= 0) {
        continue; // the triangle lies in the hemisphere behind the face
      } else if (span > small_span) {
        continue;
      }
      boxes.push_back(box);
    }
  }
  start_.assign(6 * per_face + 1, 0);
  auto each_cell = [&](const Box& box, auto&& f) {
    for (int i = box.lo[0]; i <= box.hi[0]; ++i)
      for (int j = box.lo[1]; j <= box.hi[1]; ++j) f(box.face * per_face + static_cast<std::size_t>(i) * cells_ + j);
  };
  for (const Box& box : boxes) each_cell(box, [&](std::size_t cell) { ++start_[cell + 1]; });
  for (std::size_t i = 0; i + 1 < start_.size(); ++i) start_[i + 1] += start_[i];
  items_.resize(start_.back());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (const Box& box : boxes) each_cell(box, [&](std::size_t cell) { items_[next[cell]++] = box.f; });
}

std::size_t SphereLocator::cell(const Eigen::Vector3d& d) const {
  int face = cube_face(d);
  Eigen::Vector2d p = gnomonic(d, face);
  int i = std::clamp(static_cast<int>(std::floor((p.x() + 1) * 0.5 * cells_)), 0, cells_ - 1);
  int j = std::clamp(static_cast<int>(std::floor((p.y() + 1) * 0.5 * cells_)), 0, cells_ - 1);
  return static_cast<std::size_t>(face) * cells_ * cells_ + static_cast<std::size_t>(i) * cells_ + j;
}

Eigen::Vector3d SphereLocator::weights(long f, const Eigen::Vector3d& d, double& sum) const {
  const auto& n = edge_normals_[static_cast<std::size_t>(f)];
  // Volumes of the tetrahedra (origin, d, edge): proportional to the barycentric weights of the point
  // where the ray through d meets the plane of a, b, c.
  Eigen::Vector3d w(d.dot(n[0]), d.dot(n[1]), d.dot(n[2]));
  sum = w.sum();
  return w;
}

SphereLocator::Hit SphereLocator::locate(const Eigen::Vector3d& d, long hint) const {
  Hit best;
  double best_min = -std::numeric_limits<double>::infinity();
  auto consider = [&](long f) {
    double sum = 0;
    Eigen::Vector3d w = weights(f, d, sum);
    if (!(sum > 0)) return;
    w /= sum;
    double m = w.minCoeff();
    if (m > best_min || (m == best_min && f < best.face)) {
      best_min = m;
      best.face = f;
      best.weights = w;
    }
  };
  if (hint >= 0) {
    // Strictly inside a triangle: no other can hold d, so the answer is the one the cell would give.
    // The walk steps across the edge of the most negative weight, a few triangles at most between the
    // neighbouring queries of a row or of a relaxation step; a long one gives way to the cell.
    long f = hint;
    for (int step = 0; step < 16; ++step) {
      double sum = 0;
      Eigen::Vector3d w = weights(f, d, sum);
      if (!(sum > 0)) break;
      w /= sum;
      Eigen::Index k = 0;
      if (w.minCoeff(&k) > 1e-12) {
        best.face = f;
        best.weights = w;
        // Renormalised as the cell's answer is below, so that d gets the same bits whichever way it is found.
        if (step > 0) best.weights /= best.weights.sum();
        return best;
      }
      f = across_[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)];
      if (f < 0) break;
    }
  }
  std::size_t c = cell(d);
  for (std::uint32_t i = start_[c]; i < start_[c + 1]; ++i) consider(items_[i]);
  if (best.face < 0 || best_min < -1e-9) {
    // Only a map with gaps or folds (not an embedding) gets here: the closest triangle then stands in.
    for (long f = 0; f < static_cast<long>(edge_normals_.size()); ++f) consider(f);
  }
  best.weights = best.weights.cwiseMax(0.0);
  best.weights /= best.weights.sum();
  return best;
}

} // namespace gv
