#include "tools/gv-sphmap/sphmap.h"

#include "libshared/error.h"
#include "libshared/progress.h"
#include "libshared/spherical_orientation.h"
#include "libshared/stats.h"
#include "tools/gv-sphmap/density.h"
#include "tools/gv-sphmap/kernel.h"
#include "tools/gv-sphmap/progressive_mesh.h"
#include "tools/gv-sphmap/stretch.h"

#include <algorithm>
#include <cmath>
#include <ctime>

namespace gv::sphmap {
namespace {

std::string count(long n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// A regular tetrahedron, its corners assigned so that the base faces turn outwards.
void place_tetrahedron(const ProgressiveMesh& pm, std::vector<Vec3>& sphere) {
  const double r = 1.0 / std::sqrt(3.0);
  const Vec3 corner[4] = {{r, r, r}, {r, -r, -r}, {-r, r, -r}, {-r, -r, r}};
  Triangle t = pm.base_triangles.front();
  int apex = -1;
  for (auto& u : pm.base_triangles)
    for (int v : u)
      if (v != t[0] && v != t[1] && v != t[2]) apex = v;
  sphere[t[0]] = corner[0];
  sphere[t[1]] = corner[1];
  sphere[t[2]] = corner[2];
  sphere[apex] = corner[3];
  if (spherical_orientation(sphere[t[0]], sphere[t[1]], sphere[t[2]]) < 0) std::swap(sphere[t[1]], sphere[t[2]]);
}

// A stage of the map, timed for --stats in wall seconds ("seconds") and in CPU seconds of all threads
// ("cpu_seconds"): on a loaded machine only the second says what the stage costs.
class Phase {
public:
  explicit Phase(const std::string& name) : name_(name), wall_(name), cpu_(std::clock()) {}
  ~Phase() { stop(); }
  void stop() {
    if (cpu_ < 0) return;
    wall_.stop();
    auto& slot = stats()["cpu_seconds"][name_];
    slot = (slot.is_number() ? slot.get<double>() : 0.0) + double(std::clock() - cpu_) / CLOCKS_PER_SEC;
    cpu_ = -1;
  }

private:
  std::string name_;
  Timer wall_;
  std::clock_t cpu_;
};

class Refinement {
public:
  Refinement(const Mesh& mesh, const ProgressiveMesh& pm)
      : pm_(pm), triangles_(mesh.n_faces()), alive_(mesh.n_faces(), false), sphere_(mesh.n_vertices()) {
    for (std::size_t k = 0; k < pm.base_faces.size(); ++k) {
      triangles_[pm.base_faces[k]] = pm.base_triangles[k];
      alive_[pm.base_faces[k]] = true;
    }
    place_tetrahedron(pm, sphere_);
  }

  // Undoes collapse k and places the vertex it brings back.
  void split(std::size_t k) {
    const VertexSplit& s = pm_.splits[k];
    ring_.clear();
    auto add_to_ring = [&](const Triangle& t) {
      for (int c = 0; c < 3; ++c)
        if (t[c] == s.v0) ring_.emplace_back(sphere_[t[(c + 1) % 3]], sphere_[t[(c + 2) % 3]]);
    };
    for (int m = s.first_moved; m < s.first_moved + s.moved; ++m) {
      Triangle& t = triangles_[pm_.moved_faces[m]];
      std::replace(t.begin(), t.end(), s.v1, s.v0);
      add_to_ring(t);
    }
    for (int j = 0; j < 2; ++j) {
      triangles_[s.faces[j]] = s.triangles[j];
      alive_[s.faces[j]] = true;
      add_to_ring(s.triangles[j]);
    }
    sphere_[s.v0] = split_position(sphere_[s.v1], ring_);
  }

  std::vector<Triangle> faces() const {
    std::vector<Triangle> out;
    for (std::size_t f = 0; f < triangles_.size(); ++f)
      if (alive_[f]) out.push_back(triangles_[f]);
    return out;
  }

  std::vector<Vec3>& sphere() { return sphere_; }

private:
  const ProgressiveMesh& pm_;
  std::vector<Triangle> triangles_;
  std::vector<bool> alive_;
  std::vector<Vec3> sphere_;
  std::vector<RingEdge> ring_;
};

// Refinement must rebuild the input's faces exactly: a check that the progressive mesh was recorded whole.
void check_faces(const Mesh& mesh, const std::vector<Triangle>& faces) {
  if (faces.size() != mesh.n_faces()) throw Error("", "refinement lost faces");
  for (auto f : mesh.faces()) {
    Triangle t{};
    int k = 0;
    for (auto v : mesh.fv_range(f)) t[k++] = v.idx();
    const Triangle& u = faces[f.idx()];
    bool same = false;
    for (int r = 0; r < 3; ++r) same |= u[r] == t[0] && u[(r + 1) % 3] == t[1] && u[(r + 2) % 3] == t[2];
    if (!same) throw Error("", "refinement rebuilt face " + std::to_string(f.idx()) + " differently");
  }
}

// The surface area each vertex of the base tetrahedron stands for: a third of each fine face around it,
// plus that of every vertex collapsed into it. Refinement gives a split vertex its share back.
std::vector<double> represented_area(const Mesh& mesh, const ProgressiveMesh& pm) {
  std::vector<double> area(mesh.n_vertices(), 0.0);
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    Vec3 p0 = mesh.point(mesh.from_vertex_handle(h)), p1 = mesh.point(mesh.to_vertex_handle(h));
    Vec3 p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    double third = cross(p1 - p0, p2 - p0).norm() / 6;
    for (auto v : mesh.fv_range(f)) area[v.idx()] += third;
  }
  for (auto& s : pm.splits) area[s.v1] += area[s.v0];
  return area;
}

// Unit vertex normals, each the area-weighted mean of its faces' normals, and the surface's total area.
std::vector<Vec3> vertex_normals(const Mesh& mesh, double& total_area) {
  std::vector<Vec3> normal(mesh.n_vertices(), Vec3(0, 0, 0));
  total_area = 0;
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    Vec3 p0 = mesh.point(mesh.from_vertex_handle(h)), p1 = mesh.point(mesh.to_vertex_handle(h));
    Vec3 p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    Vec3 n = cross(p1 - p0, p2 - p0);
    total_area += 0.5 * n.norm();
    for (auto v : mesh.fv_range(f)) normal[v.idx()] += n;
  }
  for (auto& n : normal) {
    double len = n.norm();
    if (len > 0) n /= len;
  }
  return normal;
}

} // namespace

std::string topology_problem(const MeshTopology& topology) {
  std::vector<std::string> problems;
  if (topology.non_manifold_edges > 0) problems.push_back(count(topology.non_manifold_edges, "non-manifold edge"));
  if (topology.non_manifold_vertices > 0) problems.push_back(count(topology.non_manifold_vertices, "non-manifold vertex"));
  if (topology.components != 1) problems.push_back(count(topology.components, "component"));
  if (topology.boundary_loops > 0) problems.push_back(count(topology.boundary_loops, "boundary loop"));
  if (topology.manifold() && topology.genus != 0) problems.push_back("genus " + std::to_string(topology.genus));
  std::string out;
  for (auto& p : problems) out += (out.empty() ? "" : ", ") + p;
  return out.empty() ? out : "not a closed genus-0 surface: " + out;
}

std::vector<Vec3> spherical_map(const Mesh& mesh, const SphmapOptions& options) {
  Phase simplify("simplify");
  ProgressiveMesh pm = simplify_to_tetrahedron(mesh);
  simplify.stop();
  Phase refine("refine");
  Refinement refinement(mesh, pm);
  std::vector<Vec3> points(mesh.n_vertices());
  for (auto v : mesh.vertices()) points[v.idx()] = mesh.point(v);
  std::vector<double> area = represented_area(mesh, pm);
  double total_area = 0;
  std::vector<Vec3> normals = vertex_normals(mesh, total_area);
  const double normal_length = options.normal_weight * std::sqrt(total_area);
  const StretchOptions level{.sweeps = options.level_sweeps, .epsilon = options.epsilon,
                             .normal_length = normal_length};
  std::size_t vertices = 4;
  double next_level = 4 * options.growth;
  Progress progress("sphere", pm.splits.size());
  for (std::size_t k = pm.splits.size(); k-- > 0;) {
    refinement.split(k);
    area[pm.splits[k].v1] -= area[pm.splits[k].v0];
    progress.step();
    if (++vertices >= next_level && k > 0) {
      optimise_stretch(refinement.faces(), points, area, normals, refinement.sphere(), level);
      next_level = vertices * options.growth;
    }
  }
  std::vector<Triangle> faces = refinement.faces();
  check_faces(mesh, faces);
  refine.stop();
  Phase final_stretch("final_stretch");
  int sweeps = optimise_stretch(faces, points, area, normals, refinement.sphere(),
                                StretchOptions{.sweeps = options.final_sweeps, .epsilon = options.epsilon,
                                               .own_area = true, .norm = options.final_norm,
                                               .normal_length = normal_length});
  final_stretch.stop();
  stats()["final_stretch_sweeps"] = sweeps;
  Phase density("density");
  optimise_density(faces, refinement.sphere(), DensityOptions{options.density_sweeps, options.epsilon});
  return std::move(refinement.sphere());
}

} // namespace gv::sphmap
