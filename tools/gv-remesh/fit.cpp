#include "tools/gv-remesh/fit.h"

#include "libshared/octahedral_grid.h"
#include "libshared/parallel_for.h"
#include "libshared/sphere_locator.h"
#include "tools/gv-remesh/remesh.h"

#include <Eigen/Geometry>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace gv::remesh {
namespace {

constexpr std::size_t kBlock = 512; // faces or vertices per parallel work item

// One sample of the mesh: where it is, where the map puts it on the sphere, the area it stands for.
struct Sample {
  Eigen::Vector3d x, s;
  double w = 0;
};

// Where a sample falls in the image: a grid triangle and the barycentric weights of its corners.
struct Footprint {
  int triangle = -1;
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
};

double face_area(const SphericalMesh& m, const std::array<int, 3>& t) {
  return 0.5 * (m.position[t[1]] - m.position[t[0]]).cross(m.position[t[2]] - m.position[t[0]]).norm();
}

// Half the weight goes to the vertices (A_v / 3 each, where the mesh has its corners and tips) and half
// to the faces, each split into k² congruent triangles with a sample at every centroid.
std::vector<Sample> mesh_samples(const SphericalMesh& m, double target_area) {
  const std::size_t F = m.faces.size(), V = m.position.size();
  std::vector<double> area(F), vertex_area(V, 0.0);
  std::vector<int> k(F);
  std::vector<std::size_t> start(F + 1, V);
  for (std::size_t f = 0; f < F; ++f) {
    area[f] = face_area(m, m.faces[f]);
    for (int v : m.faces[f]) vertex_area[static_cast<std::size_t>(v)] += area[f] / 3;
    k[f] = static_cast<int>(std::clamp(std::ceil(std::sqrt(area[f] / target_area)), 1.0, 256.0));
    start[f + 1] = start[f] + static_cast<std::size_t>(k[f]) * k[f];
  }
  std::vector<Sample> out(start[F]);
  for (std::size_t v = 0; v < V; ++v) out[v] = {m.position[v], m.sphere[v], 0.5 * vertex_area[v]};
  parallel_for((F + kBlock - 1) / kBlock, [&](std::size_t block) {
    for (std::size_t f = block * kBlock; f < std::min(F, (block + 1) * kBlock); ++f) {
      const auto& t = m.faces[f];
      const int n = k[f];
      const double w = 0.5 * area[f] / (static_cast<double>(n) * n);
      std::size_t next = start[f];
      auto add = [&](double u, double v) {
        const double a = 1 - u - v;
        out[next++] = {a * m.position[t[0]] + u * m.position[t[1]] + v * m.position[t[2]],
                       (a * m.sphere[t[0]] + u * m.sphere[t[1]] + v * m.sphere[t[2]]).normalized(), w};
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j) {
          add((i + 1.0 / 3) / n, (j + 1.0 / 3) / n);
          if (i + j + 1 < n) add((i + 2.0 / 3) / n, (j + 2.0 / 3) / n);
        }
    }
  });
  return out;
}

std::vector<Footprint> footprints(const std::vector<Sample>& samples, const SphereLocator& locator) {
  std::vector<Footprint> out(samples.size());
  // Consecutive samples lie side by side on the mesh, so each walks from the one before it.
  parallel_for((samples.size() + kBlock - 1) / kBlock, [&](std::size_t block) {
    long hint = -1;
    for (std::size_t i = block * kBlock; i < std::min(samples.size(), (block + 1) * kBlock); ++i) {
      auto hit = locator.locate(samples[i].s, hint);
      hint = hit.face;
      out[i] = {static_cast<int>(hit.face), hit.weights};
    }
  });
  return out;
}

// The grid's symmetric matrix in compressed rows: row v holds v and its ring, in increasing order.
struct Pattern {
  std::vector<int> start, column;
  int at(int row, int col) const {
    return static_cast<int>(std::lower_bound(column.begin() + start[static_cast<std::size_t>(row)],
                                             column.begin() + start[static_cast<std::size_t>(row) + 1], col) -
                            column.begin());
  }
};

Pattern grid_pattern(const OctahedralGrid& grid) {
  Pattern p;
  p.start.push_back(0);
  for (int v = 0; v < grid.vertices(); ++v) {
    auto first = grid.ring.begin() + grid.ring_start[static_cast<std::size_t>(v)];
    auto last = grid.ring.begin() + grid.ring_start[static_cast<std::size_t>(v) + 1];
    auto middle = std::lower_bound(first, last, v);
    p.column.insert(p.column.end(), first, middle);
    p.column.push_back(v);
    p.column.insert(p.column.end(), middle, last);
    p.start.push_back(static_cast<int>(p.column.size()));
  }
  return p;
}

bool flipped(const std::array<int, 3>& t, const std::vector<Eigen::Vector3d>& before,
             const std::vector<Eigen::Vector3d>& after) {
  auto normal = [&](const std::vector<Eigen::Vector3d>& p) { return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]); };
  return normal(before).dot(normal(after)) < 0;
}

long count_flipped(const std::vector<std::array<int, 3>>& triangles, const std::vector<Eigen::Vector3d>& before,
                   const std::vector<Eigen::Vector3d>& after) {
  return std::count_if(triangles.begin(), triangles.end(), [&](const auto& t) { return flipped(t, before, after); });
}

// The fit turns over some slivers of the sampled image (where the map squeezes the surface, a small
// slide along it does): the corners of each such triangle go back halfway towards their sampled
// positions, and after a few halvings all the way, until none is turned over; the sampled image has
// none, so this ends. Returns the vertices moved back.
long undo_flips(const std::vector<std::array<int, 3>>& triangles, const std::vector<Eigen::Vector3d>& sampled,
                std::vector<Eigen::Vector3d>& fitted) {
  std::vector<unsigned char> halvings(fitted.size(), 0);
  long moved = 0;
  for (bool any = true; any;) {
    any = false;
    std::vector<int> corners;
    for (const auto& t : triangles)
      if (flipped(t, sampled, fitted)) corners.insert(corners.end(), t.begin(), t.end());
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    for (int v : corners) {
      auto& p = fitted[static_cast<std::size_t>(v)];
      const auto& p0 = sampled[static_cast<std::size_t>(v)];
      if (p == p0) continue;
      if (halvings[static_cast<std::size_t>(v)]++ == 0) ++moved;
      p = halvings[static_cast<std::size_t>(v)] > 4 ? p0 : Eigen::Vector3d(0.5 * (p + p0));
      any = true;
    }
  }
  return moved;
}

std::vector<Eigen::Vector3d> vertex_positions(const OctahedralGrid& grid, const GeometryImage& image) {
  std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(grid.vertices()));
  for (int v = 0; v < grid.vertices(); ++v)
    p[static_cast<std::size_t>(v)] = image.position[static_cast<std::size_t>(grid.pixel[static_cast<std::size_t>(v)])].cast<double>();
  return p;
}

} // namespace

FitReport fit_positions(const SphericalMesh& mesh, const std::vector<Eigen::Vector3d>& direction, GeometryImage& image,
                        const FitOptions& options) {
  const OctahedralGrid grid = octahedral_grid(image.size);
  const int V = grid.vertices();
  std::vector<Eigen::Vector3d> s(static_cast<std::size_t>(V));
  for (int v = 0; v < V; ++v) s[static_cast<std::size_t>(v)] = direction[static_cast<std::size_t>(grid.pixel[static_cast<std::size_t>(v)])];
  const std::vector<Eigen::Vector3d> sampled = vertex_positions(grid, image);

  double area = 0;
  for (const auto& t : mesh.faces) area += face_area(mesh, t);
  // A mesh without area (all its points on a line, or not finite) has nothing to fit to.
  if (!(area > 0) || !std::isfinite(area)) return {};
  const double area_per_vertex = area / V;
  const std::vector<Sample> samples = mesh_samples(mesh, area_per_vertex / options.samples_per_pixel);
  const std::vector<Footprint> foot = footprints(samples, SphereLocator(s, grid.triangles));

  // The normal equations on the grid's pattern, data term first, in the samples' order.
  const Pattern pattern = grid_pattern(grid);
  std::vector<double> value(pattern.column.size(), 0.0);
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(V, 3);
  std::vector<std::array<int, 9>> slot(grid.triangles.size());
  for (std::size_t t = 0; t < grid.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) slot[t][static_cast<std::size_t>(3 * i + j)] = pattern.at(grid.triangles[t][i], grid.triangles[t][j]);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const auto& [t, b] = foot[k];
    const auto& corner = grid.triangles[static_cast<std::size_t>(t)];
    const auto& where = slot[static_cast<std::size_t>(t)];
    for (int i = 0; i < 3; ++i) {
      const double wb = samples[k].w * b[i];
      rhs.row(corner[i]) += wb * samples[k].x.transpose();
      for (int j = 0; j < 3; ++j) value[static_cast<std::size_t>(where[static_cast<std::size_t>(3 * i + j)])] += wb * b[j];
    }
  }
  // The membrane on the displacement from P₀: λ·L on the matrix, λ·L·P₀ on the right.
  const double lambda = options.lambda * area_per_vertex;
  for (int v = 0; v < V; ++v) {
    const std::size_t diagonal = static_cast<std::size_t>(pattern.at(v, v));
    for (int k = grid.ring_start[static_cast<std::size_t>(v)]; k < grid.ring_start[static_cast<std::size_t>(v) + 1]; ++k) {
      const int u = grid.ring[static_cast<std::size_t>(k)];
      value[diagonal] += lambda;
      value[static_cast<std::size_t>(pattern.at(v, u))] -= lambda;
      rhs.row(v) += lambda * (sampled[static_cast<std::size_t>(v)] - sampled[static_cast<std::size_t>(u)]).transpose();
    }
  }
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>> H(
      V, V, static_cast<Eigen::Index>(value.size()), pattern.start.data(), pattern.column.data(), value.data());

  // Solved for the displacement from P₀, so that CG's relative tolerance is one of the displacement,
  // not of the positions, which are far larger.
  Eigen::MatrixX3d P0(V, 3), D(V, 3);
  for (int v = 0; v < V; ++v) P0.row(v) = sampled[static_cast<std::size_t>(v)].transpose();
  std::array<int, 3> iterations{};
  parallel_for(3, [&](std::size_t c) {
    const auto k = static_cast<Eigen::Index>(c);
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double, Eigen::RowMajor, int>, Eigen::Lower | Eigen::Upper> cg;
    cg.setMaxIterations(options.max_iterations);
    cg.setTolerance(options.tolerance);
    cg.compute(H);
    Eigen::VectorXd residual = rhs.col(k) - H * P0.col(k);
    D.col(k) = cg.solve(residual);
    iterations[c] = static_cast<int>(cg.iterations());
  });

  std::vector<Eigen::Vector3d> fitted(static_cast<std::size_t>(V));
  for (int v = 0; v < V; ++v) fitted[static_cast<std::size_t>(v)] = (P0.row(v) + D.row(v)).transpose();
  FitReport report;
  report.flipped = count_flipped(grid.triangles, sampled, fitted);
  report.moved_back = undo_flips(grid.triangles, sampled, fitted);
  for (std::size_t i = 0; i < image.position.size(); ++i)
    image.position[i] = fitted[static_cast<std::size_t>(grid.vertex_of[i])].cast<float>();
  report.samples = static_cast<long>(samples.size());
  report.iterations = *std::max_element(iterations.begin(), iterations.end());
  return report;
}

long flipped_triangles(const GeometryImage& reference, const GeometryImage& image) {
  const OctahedralGrid grid = octahedral_grid(image.size);
  return count_flipped(grid.triangles, vertex_positions(grid, reference), vertex_positions(grid, image));
}

} // namespace gv::remesh
