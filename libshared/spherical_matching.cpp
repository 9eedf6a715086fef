#include "libshared/spherical_matching.h"

#include "libshared/canonical_directions.h"
#include "libshared/octahedral_grid.h"
#include "libshared/octahedral_subdivide.h"
#include "libshared/parallel_for.h"
#include "libshared/stats.h"
#include "libshared/spherical_matching_index.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace gv::match {
namespace {


using Feature = Eigen::Matrix<double, 9, 1>;

// A row of W with no target within the cut still has this energy, so that a vertex whose surface has no
// counterpart (a limb in another place) costs a bounded amount in the rotation's free energy.
constexpr double kOutlierEnergy = 9;

int level_of(int N) {
  int k = 0;
  while ((1 << (k + 1)) + 1 < N) ++k;
  return k; // N = 2^(k+1) + 1: level 0 is the octahedron's 3×3 grid
}

// One level of the nested subdivision: its grid, the canonical direction of each vertex, the vertex of
// the M×M grid it is, T, the triangles around each vertex and the four colour classes.
struct Level {
  int level = 0;
  OctahedralGrid grid;
  std::vector<Eigen::Vector3d> canonical;
  std::vector<int> top_vertex;
  double temperature = 0;
  std::vector<int> fan_start;                 // triangles around vertex v: fan[fan_start[v] .. fan_start[v+1])
  std::vector<std::array<int, 2>> fan;         // the other two corners, counter-clockwise after v
  std::vector<double> fan_rest;                // det[u_v, u_a, u_b] of the canonical triangle
  std::array<std::vector<int>, 4> classes;     // vertices by (row mod 2, column mod 2) of their pixel
};

Level make_level(int level, int M, const OctahedralGrid& top, const std::vector<Eigen::Vector3d>& canonical) {
  Level L;
  L.level = level;
  const int N = (1 << (level + 1)) + 1, step = (M - 1) / (N - 1);
  L.grid = octahedral_grid(N);
  const int V = L.grid.vertices();
  L.canonical.resize(static_cast<std::size_t>(V));
  L.top_vertex.resize(static_cast<std::size_t>(V));
  for (int v = 0; v < V; ++v) {
    const int p = L.grid.pixel[static_cast<std::size_t>(v)], r = p / N, c = p % N;
    const int t = top.vertex_of[static_cast<std::size_t>(r * step) * M + c * step];
    L.top_vertex[static_cast<std::size_t>(v)] = t;
    L.canonical[static_cast<std::size_t>(v)] = canonical[static_cast<std::size_t>(t)];
    // Mirrored border pixels have the same parities (N − 1 is even), so the class is the vertex's.
    L.classes[static_cast<std::size_t>((r % 2) * 2 + c % 2)].push_back(v);
  }
  double sum = 0;
  std::vector<std::vector<std::array<int, 2>>> fans(static_cast<std::size_t>(V));
  for (const auto& t : L.grid.triangles)
    for (int k = 0; k < 3; ++k) fans[static_cast<std::size_t>(t[k])].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
  L.fan_start.push_back(0);
  for (int v = 0; v < V; ++v) {
    for (const auto& ab : fans[static_cast<std::size_t>(v)]) {
      const auto &u = L.canonical[static_cast<std::size_t>(v)], &a = L.canonical[static_cast<std::size_t>(ab[0])],
                 &b = L.canonical[static_cast<std::size_t>(ab[1])];
      L.fan.push_back(ab);
      L.fan_rest.push_back(u.dot(a.cross(b)));
      sum += (u - a).norm();
    }
    L.fan_start.push_back(static_cast<int>(L.fan.size()));
  }
  L.temperature = sum / static_cast<double>(L.fan.size());
  return L;
}

// The targets of a level: canonical directions and features, indexed for the 3T cut.
struct Targets {
  std::vector<Eigen::Vector3d> direction;
  std::vector<Feature> feature;
  TargetIndex index;
  double temperature;
  double sharpen = 1; // the position part of the features is divided by σx / sharpen
  int passes = 0;     // ring averages of the smooth displacement
};

// `sharpen` divides the position part of every feature: σx / sharpen is the level's σx.
Targets make_targets(const Level& L, const std::vector<Feature>& feature, double temperature, double sharpen = 1) {
  std::vector<Feature> f(L.canonical.size());
  for (std::size_t v = 0; v < f.size(); ++v) {
    f[v] = feature[static_cast<std::size_t>(L.top_vertex[v])];
    f[v].head<3>() *= sharpen;
  }
  return {L.canonical, std::move(f), TargetIndex(L.canonical, 3 * temperature), temperature, sharpen, 0};
}

// One row of the correspondence (Eqs. 8–9 with their signs): w_j ∝ exp(−E_j) over the targets within
// 3T, computed about the row's smallest energy so that a poor match does not underflow to 0/0.
struct Row {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(); // Σ_j w_j u_j
  double free_energy = kOutlierEnergy;             // −log(Σ_j exp(−E_j) + exp(−E_out))
  int targets = 0;
};

Row correspondence(const Feature& f, const Eigen::Vector3d& s, const Targets& t) {
  thread_local std::vector<std::pair<double, int>> energy;
  energy.clear();
  const double inv_t2 = 1.0 / (t.temperature * t.temperature);
  double least = kOutlierEnergy;
  t.index.near(s, 3 * t.temperature, [&](int j) {
    const double e = (f - t.feature[static_cast<std::size_t>(j)]).squaredNorm() +
                     (s - t.direction[static_cast<std::size_t>(j)]).squaredNorm() * inv_t2;
    energy.emplace_back(e, j);
    least = std::min(least, e);
  });
  Row row;
  row.targets = static_cast<int>(energy.size());
  if (energy.empty()) return row;
  double sum = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& [e, j] : energy) {
    const double w = std::exp(least - e);
    sum += w;
    mean += w * t.direction[static_cast<std::size_t>(j)];
  }
  row.mean = mean / sum;
  row.free_energy = least - std::log(sum + std::exp(least - kOutlierEnergy));
  return row;
}

// Rotations spread evenly over SO(3): Alexa's super-Fibonacci spiral of unit quaternions (CVPR 2022).
std::vector<Eigen::Matrix3d> even_rotations(int n) {
  const double phi = std::sqrt(2.0), psi = 1.533751168755204288118041;
  std::vector<Eigen::Matrix3d> out;
  for (int i = 0; i < n; ++i) {
    const double s = i + 0.5, r = std::sqrt(s / n), R = std::sqrt(1 - s / n);
    const double alpha = 2 * M_PI * s / phi, beta = 2 * M_PI * s / psi;
    Eigen::Quaterniond q(R * std::cos(beta), r * std::sin(alpha), r * std::cos(alpha), R * std::sin(beta));
    out.push_back(q.normalized().toRotationMatrix());
  }
  return out;
}

double free_energy(const Level& L, const std::vector<Feature>& feature, const Eigen::Matrix3d& R, const Targets& t) {
  double F = 0;
  for (std::size_t v = 0; v < L.canonical.size(); ++v)
    F += correspondence(feature[static_cast<std::size_t>(L.top_vertex[v])], R * L.canonical[v], t).free_energy;
  return F;
}

// Kabsch steps with W at its optimum for the current rotation: R maximises Σ w_ij u_j · R u_i, a proper
// rotation (det +1), so that a mirrored map is impossible.
Eigen::Matrix3d refine_rotation(const Level& L, const std::vector<Feature>& feature, Eigen::Matrix3d R,
                                const Targets& t, int steps) {
  for (int k = 0; k < steps; ++k) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (std::size_t v = 0; v < L.canonical.size(); ++v) {
      Row row = correspondence(feature[static_cast<std::size_t>(L.top_vertex[v])], R * L.canonical[v], t);
      if (row.targets > 0) H += L.canonical[v] * row.mean.transpose();
    }
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    R = svd.matrixV() * D * svd.matrixU().transpose();
  }
  return R;
}

struct RotationFound {
  Eigen::Matrix3d rotation;
  double free_energy;
};

// The global rotation (MATCHING.md §3): F(R) at a coarse level for rotations spread over SO(3), the best
// few refined by Kabsch steps at that level and then at a finer one, the lowest F at the finer one kept.
RotationFound search_rotation(const std::vector<Level>& levels, const std::vector<Feature>& source,
                              const std::vector<Feature>& target, const MatchOptions& o) {
  const int top = static_cast<int>(levels.size()) - 1;
  const Level& coarse = levels[static_cast<std::size_t>(std::min(3, top))];
  const Targets t = make_targets(coarse, target, coarse.temperature);
  const auto rotations = even_rotations(o.rotations);
  std::vector<double> F(rotations.size());
  parallel_for(rotations.size(), [&](std::size_t k) { F[k] = free_energy(coarse, source, rotations[k], t); });
  std::vector<std::size_t> order(rotations.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return F[a] < F[b]; });
  const std::size_t kept = std::min<std::size_t>(4, order.size());

  const Level& fine = levels[static_cast<std::size_t>(std::min(5, top))];
  const Targets tf = make_targets(levels[static_cast<std::size_t>(std::min(fine.level + 1, top))], target, fine.temperature);
  std::vector<RotationFound> found(kept);
  parallel_for(kept, [&](std::size_t k) {
    const Level& next = levels[static_cast<std::size_t>(std::min(coarse.level + 1, top))];
    Eigen::Matrix3d R = refine_rotation(coarse, source, rotations[order[k]], make_targets(next, target, coarse.temperature), 8);
    R = refine_rotation(fine, source, R, tf, 4);
    found[k] = {R, free_energy(fine, source, R, tf)};
  });
  std::size_t best = 0;
  for (std::size_t k = 1; k < kept; ++k)
    if (found[k].free_energy < found[best].free_energy) best = k;
  return found[best];
}

// Sum of the planar areas of the triangles around each vertex over its valence: 1/D of Eq. 1 (the
// paper's weights D_0/D with D_0 = 1).
std::vector<double> inverse_density(const Level& L, const std::vector<Eigen::Vector3d>& s) {
  std::vector<double> out(s.size());
  for (std::size_t v = 0; v < s.size(); ++v) {
    double area = 0;
    for (int k = L.fan_start[v]; k < L.fan_start[v + 1]; ++k) {
      const auto& ab = L.fan[static_cast<std::size_t>(k)];
      area += 0.5 * (s[static_cast<std::size_t>(ab[0])] - s[v]).cross(s[static_cast<std::size_t>(ab[1])] - s[v]).norm();
    }
    out[v] = area / (L.fan_start[v + 1] - L.fan_start[v]);
  }
  return out;
}

// Eq. 3's density-weighted 1-ring mean of vertex v.
Eigen::Vector3d ring_mean(const Level& L, std::size_t v, const std::vector<Eigen::Vector3d>& s, const std::vector<double>& w) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0;
  for (int k = L.grid.ring_start[v]; k < L.grid.ring_start[v + 1]; ++k) {
    const auto n = static_cast<std::size_t>(L.grid.ring[static_cast<std::size_t>(k)]);
    sum += w[n] * s[n];
    total += w[n];
  }
  return sum / total;
}

// The largest fraction of the step from s to p that keeps every triangle around v at or above the area
// floor: det[s + t(p − s), a, b] is linear in t, so each triangle bounds t in closed form.
double kernel_step(const Level& L, std::size_t v, const Eigen::Vector3d& s, const Eigen::Vector3d& p,
                   const std::vector<Eigen::Vector3d>& all, double floor) {
  const Eigen::Vector3d d = p - s;
  double t = 1;
  for (int k = L.fan_start[v]; k < L.fan_start[v + 1]; ++k) {
    const auto& ab = L.fan[static_cast<std::size_t>(k)];
    const Eigen::Vector3d n = all[static_cast<std::size_t>(ab[0])].cross(all[static_cast<std::size_t>(ab[1])]);
    const double now = s.dot(n), change = d.dot(n), least = floor * L.fan_rest[static_cast<std::size_t>(k)];
    if (change >= 0) continue;
    t = std::min(t, now > least ? (now - least) / -change : 0.0);
  }
  return std::max(t, 0.0);
}

struct LevelState {
  std::vector<Eigen::Vector3d> s;
};

// The rest term: the Laplacian coordinate of each vertex in the level's rest mesh, with Eq. 3's weights
// there; added to the ring mean (carried to s_i by the rotation taking the rest position to it), it makes
// the rest mesh a fixed point of the regulariser. The rest mesh is the level's start: the rotated
// canonical mesh at the first level, the coarser level's result subdivided after it, so that each level
// keeps the deformation the coarser ones found and the regulariser resists only what is new.
std::vector<Eigen::Vector3d> rest_laplacian(const Level& L, const std::vector<Eigen::Vector3d>& rest) {
  const auto w = inverse_density(L, rest);
  std::vector<Eigen::Vector3d> out(rest.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = rest[v] - ring_mean(L, v, rest, w);
  return out;
}

// The smooth part of the displacement from each source vertex to the target point it now matches: the
// soft-assigned target position minus its own, averaged over `passes` rings. Once the coarse levels have
// put each limb near its place, a limb that moved between the frames is carried by this field, so the
// finer levels compare what is left (the local, non-rigid residual) at a σx that shrinks with T.
std::vector<Eigen::Vector3d> smooth_displacement(const Level& L, const std::vector<Feature>& source, const Targets& t,
                                                 const std::vector<Eigen::Vector3d>& s, int passes) {
  std::vector<Eigen::Vector3d> d(s.size(), Eigen::Vector3d::Zero());
  parallel_for(s.size(), [&](std::size_t v) {
    const Feature& f = source[static_cast<std::size_t>(L.top_vertex[v])];
    thread_local std::vector<std::pair<double, int>> energy;
    energy.clear();
    const double inv_t2 = 1.0 / (t.temperature * t.temperature);
    double least = 1e300;
    t.index.near(s[v], 3 * t.temperature, [&](int j) {
      // At the paper's σx: the target's features are sharpened for the level.
      Feature g = t.feature[static_cast<std::size_t>(j)];
      g.head<3>() /= t.sharpen;
      const double e = (f - g).squaredNorm() + (s[v] - t.direction[static_cast<std::size_t>(j)]).squaredNorm() * inv_t2;
      energy.emplace_back(e, j);
      least = std::min(least, e);
    });
    if (energy.empty()) return;
    double sum = 0;
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (const auto& [e, j] : energy) {
      const double w = std::exp(least - e);
      sum += w;
      x += w * t.feature[static_cast<std::size_t>(j)].head<3>() / t.sharpen;
    }
    d[v] = x / sum - f.head<3>();
  });
  std::vector<Eigen::Vector3d> next(d.size());
  for (int k = 0; k < passes; ++k) {
    parallel_for(d.size(), [&](std::size_t v) {
      Eigen::Vector3d sum = d[v];
      for (int r = L.grid.ring_start[v]; r < L.grid.ring_start[v + 1]; ++r) sum += d[static_cast<std::size_t>(L.grid.ring[static_cast<std::size_t>(r)])];
      next[v] = sum / (1 + L.grid.ring_start[v + 1] - L.grid.ring_start[v]);
    });
    std::swap(d, next);
  }
  return d;
}

double match_level(const Level& L, const std::vector<Feature>& source_all, const Targets& t, LevelState& state,
                   const MatchOptions& o, LevelReport& report) {
  const auto start = std::chrono::steady_clock::now();
  // The level's own source features: positions carried by the smooth displacement, at the level's σx.
  std::vector<Feature> source = source_all;
  if (t.sharpen != 1) {
    const auto d = smooth_displacement(L, source_all, t, state.s, t.passes);
    for (std::size_t v = 0; v < d.size(); ++v) {
      auto& f = source[static_cast<std::size_t>(L.top_vertex[v])];
      f.head<3>() = (f.head<3>() + d[v]) * t.sharpen;
    }
  }
  const std::vector<Eigen::Vector3d> at_start = state.s;
  const auto rest = rest_laplacian(L, at_start);
  auto& s = state.s;
  std::vector<double> move(s.size(), 0);
  report.level = L.level;
  report.vertices = static_cast<int>(s.size());
  auto regularised = [&](std::size_t v, const std::vector<double>& w) {
    const Eigen::Quaterniond carry = Eigen::Quaterniond::FromTwoVectors(at_start[v], s[v]);
    return Eigen::Vector3d(ring_mean(L, v, s, w) + carry * rest[v]);
  };
  // Only vertices that moved, or beside one that moved, by ε in the last iteration are worth another
  // update: at the finest levels most settle within a few iterations while a few keep going.
  std::vector<char> active(s.size(), 1);
  for (report.iterations = 0; report.iterations < o.max_iterations;) {
    const auto w = inverse_density(L, s);
    for (const auto& members : L.classes)
      parallel_for(members.size(), [&](std::size_t k) {
        const auto v = static_cast<std::size_t>(members[k]);
        if (!active[v]) {
          move[v] = 0;
          return;
        }
        const Row row = correspondence(source[static_cast<std::size_t>(L.top_vertex[v])], s[v], t);
        const Eigen::Vector3d m = row.targets > 0 ? row.mean : s[v];
        const Eigen::Vector3d goal = ((1 - o.lambda) * m + o.lambda * regularised(v, w)).normalized();
        const double step = kernel_step(L, v, s[v], goal, s, o.area_floor);
        const Eigen::Vector3d next = (s[v] + step * (goal - s[v])).normalized();
        move[v] = (next - s[v]).norm();
        s[v] = next;
      });
    ++report.iterations;
    report.max_move = *std::max_element(move.begin(), move.end());
    if (report.max_move < o.epsilon) break;
    for (std::size_t v = 0; v < s.size(); ++v) {
      bool moved = move[v] >= o.epsilon;
      for (int k = L.grid.ring_start[v]; k < L.grid.ring_start[v + 1] && !moved; ++k)
        moved = move[static_cast<std::size_t>(L.grid.ring[static_cast<std::size_t>(k)])] >= o.epsilon;
      active[v] = moved;
    }
  }
  // Eq. 4 with W at its optimum: the rows' free energies and the regulariser's squared residuals.
  const auto w = inverse_density(L, s);
  double energy = 0;
  const double inv_t2 = 1.0 / (L.temperature * L.temperature);
  for (std::size_t v = 0; v < s.size(); ++v) {
    const Row row = correspondence(source[static_cast<std::size_t>(L.top_vertex[v])], s[v], t);
    energy += (1 - o.lambda) * row.free_energy + o.lambda * (s[v] - regularised(v, w)).squaredNorm() * inv_t2;
  }
  report.flips = 0;
  for (const auto& tri : L.grid.triangles)
    if (!(s[static_cast<std::size_t>(tri[0])].dot(s[static_cast<std::size_t>(tri[1])].cross(s[static_cast<std::size_t>(tri[2])])) > 0))
      ++report.flips;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return energy;
}

// Area-weighted centroid of a surface given on the grid's triangles.
Eigen::Vector3d centroid(const OctahedralGrid& grid, const std::vector<Eigen::Vector3d>& x) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (const auto& t : grid.triangles) {
    const auto &a = x[static_cast<std::size_t>(t[0])], &b = x[static_cast<std::size_t>(t[1])], &c = x[static_cast<std::size_t>(t[2])];
    const double A = 0.5 * (b - a).cross(c - a).norm();
    sum += A * (a + b + c) / 3;
    area += A;
  }
  return area > 0 ? Eigen::Vector3d(sum / area) : Eigen::Vector3d::Zero();
}

// The data term's attributes scaled by their σ, so that E_disparity of a pair is |f_i − f_j|²; the
// source's turned by `yaw` about the vertical. Normals and colours count only when both surfaces have them.
std::vector<Feature> features(const SurfaceSamples& x, const OctahedralGrid& grid, bool normals, bool colours,
                              double yaw, const MatchOptions& o) {
  const Eigen::Vector3d centre = o.keep_centroids ? Eigen::Vector3d::Zero() : centroid(grid, x.position);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Feature> f(x.position.size(), Feature::Zero());
  for (std::size_t v = 0; v < f.size(); ++v) {
    f[v].segment<3>(0) = turn * (x.position[v] - centre) / o.sigma_x;
    if (normals) f[v].segment<3>(3) = turn * x.normal[v] / o.sigma_n;
    if (colours) f[v].segment<3>(6) = x.colour[v] * 255.0 / o.sigma_c;
  }
  return f;
}

} // namespace

long inverted_triangles(const std::vector<Eigen::Vector3d>& s, int M) {
  long count = 0;
  for (const auto& t : octahedral_grid(M).triangles)
    if (!(s[static_cast<std::size_t>(t[0])].dot(s[static_cast<std::size_t>(t[1])].cross(s[static_cast<std::size_t>(t[2])])) > 0))
      ++count;
  return count;
}

std::vector<Eigen::Vector3d> match_spheres(const SurfaceSamples& source, const SurfaceSamples& target, int M,
                                           const MatchOptions& o, MatchReport& report,
                                           const std::vector<Eigen::Vector3d>* init) {
  const OctahedralGrid top_grid = octahedral_grid(M);
  const auto canonical = canonical_directions(M);
  const int top = level_of(M);
  std::vector<Level> levels;
  for (int l = 0; l <= top; ++l) levels.push_back(make_level(l, M, top_grid, canonical));
  const bool normals = !source.normal.empty() && !target.normal.empty();
  const bool colours = !source.colour.empty() && !target.colour.empty();
  const auto target_f = features(target, top_grid, normals, colours, 0, o);

  std::vector<Feature> source_f;
  LevelState state;
  int first = init ? top - std::max(o.levels, 1) + 1 : o.levels > 0 ? std::max(0, top - o.levels + 1) : 0;
  first = std::max(first, 0);
  if (init) {
    source_f = features(source, top_grid, normals, colours, 0, o);
    const Level& L = levels[static_cast<std::size_t>(first)];
    for (std::size_t v = 0; v < L.canonical.size(); ++v) state.s.push_back((*init)[static_cast<std::size_t>(L.top_vertex[v])]);
  } else {
    Timer timer("rotation");
    const int K = std::max(o.yaw_search, 1);
    for (int k = 0; k < K; ++k) {
      const double yaw = 2 * M_PI * k / K;
      auto f = features(source, top_grid, normals, colours, yaw, o);
      RotationFound found = search_rotation(levels, f, target_f, o);
      if (k == 0 || found.free_energy < report.rotation_free_energy) {
        report.rotation = found.rotation;
        report.rotation_free_energy = found.free_energy;
        report.yaw = yaw;
        source_f = std::move(f);
      }
    }
    for (const auto& u : levels[static_cast<std::size_t>(first)].canonical) state.s.push_back(report.rotation * u);
  }

  for (int l = first; l <= top; ++l) {
    const Level& L = levels[static_cast<std::size_t>(l)];
    if (l > first) state.s = octahedral_subdivide(levels[static_cast<std::size_t>(l - 1)].grid, state.s, L.grid);
    // Past level 3 (the 17×17 grid, limbs a few vertices across) the displacement is carried and σx
    // shrinks with T, to a tenth at most.
    const int carried = std::max(0, l - 3);
    const double sharpen = carried > 0 ? std::min(10.0, levels[3].temperature / L.temperature) : 1;
    // Targets two levels finer than the moving vertices (up to the finest), so that a vertex finds the
    // target's surface near where it truly is rather than at the nearest of its own level's samples (the
    // sub-sample bias of MATCHING.md §4). On walk frames 1 onto 0 at 257²: 9.3 mm mean one level finer,
    // 8.6 two, 8.3 three, for 4.5, 5.3 and 6.0 s of CPU.
    const int target_level = std::min(l + 2, top);
    Targets t = make_targets(levels[static_cast<std::size_t>(target_level)], target_f, L.temperature, sharpen);
    t.passes = carried > 0 ? std::min(128, 2 << (2 * (carried - 1))) : 0;
    LevelReport level;
    report.energy = match_level(L, source_f, t, state, o, level);
    report.levels.push_back(level);
  }
  report.flips = report.levels.back().flips;
  return std::move(state.s);
}

} // namespace gv::match
