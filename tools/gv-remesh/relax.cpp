#include "tools/gv-remesh/relax.h"

#include "libshared/octahedral.h"
#include "libshared/octahedral_subdivide.h"
#include "libshared/parallel_for.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>

namespace gv::remesh {
namespace {

constexpr std::size_t kBlock = 256;

// Spherical excess of the triangle a b c (Van Oosterom & Strackee), signed by its orientation.
double spherical_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  double triple = a.dot(b.cross(c));
  return 2 * std::atan2(triple, 1 + a.dot(b) + b.dot(c) + c.dot(a));
}

} // namespace

std::vector<double> spherical_density(const std::vector<Eigen::Vector3d>& S, const std::vector<std::array<int, 3>>& F) {
  std::vector<double> area(S.size(), 0.0), valence(S.size(), 0.0);
  for (const auto& t : F) {
    double a = std::abs(spherical_area(S[t[0]], S[t[1]], S[t[2]]));
    for (int v : t) {
      area[v] += a;
      valence[v] += 1;
    }
  }
  std::vector<double> density(S.size());
  for (std::size_t v = 0; v < S.size(); ++v) density[v] = area[v] > 0 ? valence[v] / area[v] : 0.0;
  return density;
}

std::vector<Eigen::Vector3d> regular_directions(const OctahedralGrid& grid) {
  std::vector<Eigen::Vector3d> s(static_cast<std::size_t>(grid.vertices()));
  for (int v = 0; v < grid.vertices(); ++v) {
    int p = grid.pixel[static_cast<std::size_t>(v)];
    s[static_cast<std::size_t>(v)] = octahedral_direction(p / grid.N, p % grid.N, grid.N);
  }
  return s;
}

std::vector<Eigen::Vector3d> relax_coarse_to_fine(const OctahedralGrid& grid, const SphereLocator& locator,
                                                  const std::vector<std::array<int, 3>>& F,
                                                  const std::vector<double>& density, const RelaxOptions& options) {
  OctahedralGrid level = octahedral_grid(std::min(grid.N, 5));
  auto s = relax_grid(level, regular_directions(level), locator, F, density, options);
  while (level.N < grid.N) {
    OctahedralGrid finer = level.N * 2 - 1 == grid.N ? grid : octahedral_grid(level.N * 2 - 1);
    s = relax_grid(finer, octahedral_subdivide(level, s, finer), locator, F, density, options);
    level = std::move(finer);
  }
  return s;
}

std::vector<Eigen::Vector3d> relax_grid(const OctahedralGrid& grid, std::vector<Eigen::Vector3d> s,
                                        const SphereLocator& locator, const std::vector<std::array<int, 3>>& F,
                                        const std::vector<double>& density, const RelaxOptions& options) {
  const int V = grid.vertices();
  std::vector<long> face(static_cast<std::size_t>(V), -1);
  std::vector<double> weight(static_cast<std::size_t>(V)), area(static_cast<std::size_t>(V));
  std::vector<Eigen::Vector3d> next(s.size());
  // A uniform target (gv-remesh's default, D_0 = D^0) is the same wherever a vertex lies: no need to
  // find the mesh triangle under it.
  const bool uniform = std::adjacent_find(density.begin(), density.end(), std::not_equal_to<>()) == density.end();
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    std::fill(area.begin(), area.end(), 0.0);
    for (const auto& t : grid.triangles) {
      double a = spherical_area(s[t[0]], s[t[1]], s[t[2]]);
      for (int v : t) area[static_cast<std::size_t>(v)] += a;
    }
    // In blocks of consecutive vertices (neighbours on the grid), so that a vertex with no triangle from
    // the previous iteration walks from the one before it.
    parallel_for((s.size() + kBlock - 1) / kBlock, [&](std::size_t block) {
      long previous = -1;
      for (std::size_t v = block * kBlock; v < std::min(s.size(), (block + 1) * kBlock); ++v) {
        double target = density.empty() ? 0.0 : density[0];
        if (!uniform) {
          auto hit = locator.locate(s[v], face[v] >= 0 ? face[v] : previous);
          face[v] = previous = hit.face;
          const auto& t = F[static_cast<std::size_t>(hit.face)];
          target = hit.weights[0] * density[t[0]] + hit.weights[1] * density[t[1]] + hit.weights[2] * density[t[2]];
        }
        double valence = grid.ring_start[v + 1] - grid.ring_start[v];
        // D_0 / D with D = valence / area: the grid's own density at v.
        weight[v] = target * area[v] / valence;
      }
    });
    parallel_for(s.size(), [&](std::size_t v) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      double total = 0;
      for (int k = grid.ring_start[v]; k < grid.ring_start[v + 1]; ++k) {
        auto n = static_cast<std::size_t>(grid.ring[static_cast<std::size_t>(k)]);
        mean += weight[n] * s[n];
        total += weight[n];
      }
      next[v] = total > 0 ? (s[v] + options.step * (mean / total - s[v])).normalized() : s[v];
    });
    // Undo the moves of every vertex of a folded triangle until none is folded; the previous positions
    // had none, so this ends.
    for (bool folded = true; folded;) {
      folded = false;
      for (const auto& t : grid.triangles) {
        if (next[t[0]].dot(next[t[1]].cross(next[t[2]])) > 0) continue;
        for (int v : t) {
          if (next[v] != s[v]) {
            next[v] = s[v];
            folded = true;
          }
        }
      }
    }
    std::swap(s, next);
  }
  return s;
}

} // namespace gv::remesh
