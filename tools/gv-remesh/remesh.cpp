#include "tools/gv-remesh/remesh.h"

#include "formats/mesh.h"
#include "libshared/error.h"
#include "libshared/mesh_arrays.h"
#include "libshared/mirror_sync.h"
#include "libshared/octahedral.h"
#include "libshared/octahedral_grid.h"
#include "libshared/octahedral_representative.h"
#include "libshared/parallel_for.h"
#include "libshared/sphere_embedding.h"
#include "libshared/sphere_locator.h"
#include "libshared/stats.h"
#include "tools/gv-remesh/fit.h"
#include "tools/gv-remesh/relax.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gv::remesh {
namespace {

// Directions of every pixel of the N×N image from the relaxed directions of the M×M grid, linear in the
// grid triangle (the file's triangulation) that holds the pixel's (u, v): the piecewise-linear map that
// the grid stands for, which keeps border points on the border and the quadrants' diagonals where
// they are.
std::vector<Eigen::Vector3d> pixel_directions(const OctahedralGrid& grid, const std::vector<Eigen::Vector3d>& relaxed, int N) {
  const int M = grid.N, half = (M - 1) / 2;
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(N) * N);
  auto at = [&](int r, int c) -> const Eigen::Vector3d& {
    return relaxed[static_cast<std::size_t>(grid.vertex_of[static_cast<std::size_t>(r) * M + c])];
  };
  const double scale = static_cast<double>(M - 1) / (N - 1);
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      const double y = r * scale, x = c * scale;
      const int r0 = std::min(static_cast<int>(y), M - 2), c0 = std::min(static_cast<int>(x), M - 2);
      const double fy = y - r0, fx = x - c0;
      const Eigen::Vector3d &a = at(r0, c0), &b = at(r0, c0 + 1), &d = at(r0 + 1, c0), &e = at(r0 + 1, c0 + 1);
      Eigen::Vector3d p;
      if ((r0 >= half) == (c0 >= half)) // cell split along b–d (octahedral_triangles)
        p = fx + fy <= 1 ? Eigen::Vector3d(a + fx * (b - a) + fy * (d - a))
                         : Eigen::Vector3d(e + (1 - fx) * (d - e) + (1 - fy) * (b - e));
      else // split along a–e
        p = fx >= fy ? Eigen::Vector3d(a + (fx - fy) * (b - a) + fy * (e - a))
                     : Eigen::Vector3d(a + fx * (e - a) + (fy - fx) * (d - a));
      out[static_cast<std::size_t>(r) * N + c] = p.normalized();
    }
  return out;
}

// The checks of spherical_mesh after the arrays are filled: faces, then the embedding itself, judged as
// gv-sphmap judges the maps it writes.
void check_embedding(const SphericalMesh& m, const std::string& path) {
  if (m.faces.empty()) throw Error(path, "no faces");
  SphereEmbedding e = sphere_embedding(m.sphere, m.faces);
  if (!e.embedding()) throw Error(path, "the \"sphere\" property " + e.problem());
}

Eigen::Vector3d unit_sphere_direction(const Eigen::Vector3d& s, std::size_t v, const std::string& path) {
  if (!s.allFinite() || std::abs(s.norm() - 1) > 1e-3)
    throw Error(path, "sphere direction of vertex " + std::to_string(v) + " is not a unit vector");
  return s.normalized();
}

Eigen::Vector3d unit_normal(const Eigen::Vector3d& n) {
  return n.allFinite() && n.norm() > 0 ? n.normalized() : Eigen::Vector3d::Zero();
}

// Every directed edge once and its reverse present: a closed surface, consistently oriented, without
// edges of three or more faces. With an embedding on the sphere (check_embedding) that is a sphere,
// which read_mesh would hold too.
bool closed_and_oriented(std::size_t vertices, const Eigen::MatrixX3i& F) {
  std::vector<std::uint32_t> start(vertices + 1, 0), head(3 * static_cast<std::size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++start[static_cast<std::size_t>(F(f, k)) + 1];
  for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) head[fill[static_cast<std::size_t>(F(f, k))]++] = static_cast<std::uint32_t>(F(f, (k + 1) % 3));
  for (std::size_t v = 0; v < vertices; ++v) {
    std::sort(head.begin() + start[v], head.begin() + start[v + 1]);
    if (std::adjacent_find(head.begin() + start[v], head.begin() + start[v + 1]) != head.begin() + start[v + 1]) return false;
  }
  for (std::size_t v = 0; v < vertices; ++v)
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const std::uint32_t w = head[i];
      if (!std::binary_search(head.begin() + start[w], head.begin() + start[w + 1], static_cast<std::uint32_t>(v))) return false;
    }
  return true;
}

} // namespace

SphericalMesh spherical_mesh(const MeshArrays& mesh, const std::string& path) {
  if (mesh.S.rows() == 0) throw Error(path, "no \"sphere\" property (make it with gv-sphmap)");
  SphericalMesh m;
  const auto V = static_cast<std::size_t>(mesh.V.rows());
  m.sphere.resize(V);
  m.position.resize(V);
  m.normal.resize(V);
  for (std::size_t v = 0; v < V; ++v) {
    const auto i = static_cast<Eigen::Index>(v);
    m.sphere[v] = unit_sphere_direction(mesh.S.row(i).transpose(), v, path);
    m.position[v] = mesh.V.row(i).transpose();
    m.normal[v] = unit_normal(mesh.N.row(i).transpose());
  }
  for (Eigen::Index v = 0; v < mesh.M.rows(); ++v) m.material.push_back(mesh.M.row(v).transpose());
  for (Eigen::Index v = 0; v < mesh.C.rows(); ++v) m.colour.push_back(mesh.C.row(v).transpose());
  m.faces.resize(static_cast<std::size_t>(mesh.F.rows()));
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) m.faces[f][static_cast<std::size_t>(k)] = mesh.F(static_cast<Eigen::Index>(f), k);
  check_embedding(m, path);
  return m;
}

SphericalMesh spherical_mesh(const Mesh& mesh, const std::string& path, bool colours) {
  MeshArrays arrays = mesh_arrays(mesh);
  if (!colours) arrays.C.resize(0, 3);
  return spherical_mesh(arrays, path);
}

SphericalMesh read_spherical_mesh(const std::string& path) {
  const MeshArrays raw = read_raw_mesh(path);
  if (raw.S.rows() == 0 || raw.N.rows() == 0 || !closed_and_oriented(static_cast<std::size_t>(raw.V.rows()), raw.F)) {
    MeshContents contents;
    Mesh mesh = read_mesh(path, &contents);
    return spherical_mesh(mesh, path, contents.colours);
  }
  return spherical_mesh(raw, path);
}

bool valid_size(int N) {
  if (N == 255) return true;
  for (int k = 1; k <= 12; ++k)
    if (N == (1 << k) + 1) return true;
  return false;
}

std::vector<Eigen::Vector3d> image_directions(const SphericalMesh& mesh, const SphereLocator& locator,
                                              const RemeshOptions& options) {
  const int N = options.size;
  std::vector<Eigen::Vector3d> direction(static_cast<std::size_t>(N) * N);
  if (options.relax_iterations <= 0) {
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) direction[static_cast<std::size_t>(r) * N + c] = octahedral_direction(r, c, N);
    return direction;
  }
  const RelaxOptions relax{options.relax_iterations, options.relax_step};
  std::vector<double> density = spherical_density(mesh.sphere, mesh.faces);
  for (auto& d : density) d = std::pow(d, options.density_power);
  OctahedralGrid grid = octahedral_grid(N == 255 ? 257 : N);
  auto relaxed = relax_coarse_to_fine(grid, locator, mesh.faces, density, relax);
  if (N == 255) {
    // The 255 grid is an octahedral grid too (127 cells a side per quadrant), with its own density:
    // started from the relaxed 257 grid, it is relaxed once more on its own vertices.
    OctahedralGrid grid255 = octahedral_grid(255);
    auto at_pixel = pixel_directions(grid, relaxed, 255);
    std::vector<Eigen::Vector3d> start(static_cast<std::size_t>(grid255.vertices()));
    for (int v = 0; v < grid255.vertices(); ++v)
      start[static_cast<std::size_t>(v)] = at_pixel[static_cast<std::size_t>(grid255.pixel[static_cast<std::size_t>(v)])];
    relaxed = relax_grid(grid255, std::move(start), locator, mesh.faces, density, relax);
    grid = std::move(grid255);
  }
  for (std::size_t i = 0; i < direction.size(); ++i) direction[i] = relaxed[static_cast<std::size_t>(grid.vertex_of[i])];
  return direction;
}

GeometryImage resample(const SphericalMesh& mesh, const SphereLocator& locator,
                       const std::vector<Eigen::Vector3d>& direction, int N) {
  GeometryImage image;
  image.size = N;
  const std::size_t pixels = static_cast<std::size_t>(N) * N;
  image.position.resize(pixels);
  image.normal.resize(pixels);
  if (!mesh.colour.empty()) image.colour.resize(pixels);
  std::vector<Eigen::Vector3f> material(mesh.material.empty() ? 0 : pixels);
  // Row by row, each pixel's search starting from its left neighbour's triangle; mirrored border pixels
  // are copied from their representative afterwards.
  parallel_for(static_cast<std::size_t>(N), [&](std::size_t r) {
    long hint = -1;
    for (int c = 0; c < N; ++c) {
      const std::size_t i = r * N + c;
      if (octahedral_representative(static_cast<int>(i), N) != static_cast<int>(i)) continue;
      auto hit = locator.locate(direction[i], hint);
      hint = hit.face;
      const auto& t = mesh.faces[static_cast<std::size_t>(hit.face)];
      const Eigen::Vector3d& w = hit.weights;
      image.position[i] = (w[0] * mesh.position[t[0]] + w[1] * mesh.position[t[1]] + w[2] * mesh.position[t[2]]).cast<float>();
      Eigen::Vector3d n = w[0] * mesh.normal[t[0]] + w[1] * mesh.normal[t[1]] + w[2] * mesh.normal[t[2]];
      image.normal[i] = (n.norm() > 0 ? n.normalized() : direction[i]).cast<float>();
      if (!mesh.colour.empty())
        image.colour[i] = w.cast<float>()[0] * mesh.colour[t[0]] + w.cast<float>()[1] * mesh.colour[t[1]] +
                          w.cast<float>()[2] * mesh.colour[t[2]];
      if (!material.empty())
        material[i] = (w[0] * mesh.material[t[0]] + w[1] * mesh.material[t[1]] + w[2] * mesh.material[t[2]]).cast<float>();
    }
  });
  mirror_sync(image.position, N);
  mirror_sync(image.normal, N);
  if (!image.colour.empty()) mirror_sync(image.colour, N);
  if (!material.empty()) {
    mirror_sync(material, N);
    set_vector_channels(image, "M", material);
  }
  return image;
}

GeometryImage remesh(const SphericalMesh& mesh, const RemeshOptions& options) {
  Timer index_timer("index");
  SphereLocator locator(mesh.sphere, mesh.faces);
  index_timer.stop();
  Timer relax_timer("relax");
  std::vector<Eigen::Vector3d> direction = image_directions(mesh, locator, options);
  relax_timer.stop();
  Timer timer("resample");
  GeometryImage image = resample(mesh, locator, direction, options.size);
  timer.stop();
  if (options.fit) {
    Timer fit_timer("fit");
    FitReport report = fit_positions(mesh, direction, image, options.fitting);
    auto& s = stats();
    s["fit_samples"] = report.samples;
    s["fit_iterations"] = report.iterations;
    s["fit_flipped"] = report.flipped;
    s["fit_moved_back"] = report.moved_back;
  }
  return image;
}

Mesh geometry_image_mesh(const GeometryImage& image) {
  OctahedralGrid grid = octahedral_grid(image.size);
  Mesh mesh;
  const bool colours = !image.colour.empty();
  for (int v = 0; v < grid.vertices(); ++v) {
    auto p = static_cast<std::size_t>(grid.pixel[static_cast<std::size_t>(v)]);
    const auto& x = image.position[p];
    auto h = mesh.add_vertex(Mesh::Point(x.x(), x.y(), x.z()));
    if (colours) {
      Eigen::Vector3f c = (image.colour[p].cwiseMax(0.0f).cwiseMin(1.0f) * 255.0f).array().round();
      mesh.set_color(h, Mesh::Color(static_cast<unsigned char>(c.x()), static_cast<unsigned char>(c.y()),
                                    static_cast<unsigned char>(c.z())));
    }
  }
  for (const auto& t : grid.triangles)
    mesh.add_face(Mesh::VertexHandle(t[0]), Mesh::VertexHandle(t[1]), Mesh::VertexHandle(t[2]));
  mesh.update_normals();
  return mesh;
}

} // namespace gv::remesh
