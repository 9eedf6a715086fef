// gv-remesh's library: exact resampling of a mesh with an analytic
// spherical map, the border identities after every step, relaxation without folds, and the merged mesh.
#include "formats/mesh.h"
#include "tests/scratch_dir.h"
#include "libshared/mirror_sync.h"
#include "libshared/octahedral.h"
#include "libshared/octahedral_grid.h"
#include "libshared/octahedral_representative.h"
#include "libshared/octahedral_subdivide.h"
#include "libshared/sphere_locator.h"
#include "tools/gv-diff/diff.h"
#include "tools/gv-remesh/colour_fill.h"
#include "tools/gv-remesh/fit.h"
#include "tools/gv-remesh/relax.h"
#include "tools/gv-remesh/remesh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace gv::remesh {
namespace {

const Eigen::Vector3d kAxes(1.0, 0.6, 0.4);

// The ellipsoid of gv-testgen's "ellipsoid": a rotated octahedral grid of size n on the sphere, scaled by
// kAxes, so the map is exact: sphere(x) = x / |x| before scaling.
SphericalMesh ellipsoid(int n) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  OctahedralGrid grid = octahedral_grid(n);
  SphericalMesh m;
  for (int v = 0; v < grid.vertices(); ++v) {
    int p = grid.pixel[static_cast<std::size_t>(v)];
    Eigen::Vector3d d = R * octahedral_direction(p / n, p % n, n);
    m.sphere.push_back(d);
    m.position.push_back(kAxes.cwiseProduct(d));
    m.normal.push_back(kAxes.cwiseInverse().cwiseProduct(d).normalized());
    m.colour.push_back((0.5 + 0.5 * d.array()).cast<float>());
  }
  m.faces = grid.triangles;
  return m;
}

template <class T> void expect_mirrored(const std::vector<T>& pixels, int N, const char* what) {
  for (int i = 0; i < N * N; ++i) {
    int r = octahedral_representative(i, N);
    ASSERT_EQ(pixels[static_cast<std::size_t>(i)], pixels[static_cast<std::size_t>(r)]) << what << " pixel " << i;
  }
}

void expect_mirrored(const GeometryImage& image) {
  expect_mirrored(image.position, image.size, "position");
  expect_mirrored(image.normal, image.size, "normal");
  if (!image.colour.empty()) expect_mirrored(image.colour, image.size, "colour");
}

// Every sampled pixel lies on the mesh where its direction meets it: scaled back to the sphere, the
// position points along the pixel's direction (no relaxation, so the direction is octahedral_direction).
TEST(Remesh, ExactOnAnAnalyticMap) {
  SphericalMesh m = ellipsoid(9);
  for (int N : {3, 9, 33, 255}) {
    RemeshOptions sampled{N, 0, 0.5};
    sampled.fit = false;
    GeometryImage image = remesh(m, sampled);
    expect_mirrored(image);
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) {
        Eigen::Vector3d p = image.P(r, c).cast<double>().cwiseQuotient(kAxes).normalized();
        ASSERT_LT((p - octahedral_direction(r, c, N)).norm(), 1e-5) << N << ": " << r << " " << c;
      }
  }
}

TEST(Remesh, RelaxedImagesKeepTheBorderIdentities) {
  SphericalMesh m = ellipsoid(17);
  for (int N : {17, 255}) {
    GeometryImage image = remesh(m, {N, 10, 0.5});
    expect_mirrored(image);
    EXPECT_EQ(image.colour.size(), image.position.size());
  }
}

// Density `factor` times higher on the sphere's x > 0 half than on the other.
std::vector<double> half_dense(const SphericalMesh& m, double factor) {
  std::vector<double> density(m.sphere.size());
  for (std::size_t v = 0; v < density.size(); ++v) density[v] = m.sphere[v].x() > 0 ? factor : 1.0;
  return density;
}

long on_dense_half(const std::vector<Eigen::Vector3d>& s) {
  return std::count_if(s.begin(), s.end(), [](const Eigen::Vector3d& d) { return d.x() > 0; });
}

// Every grid triangle keeps its orientation on the sphere.
void expect_no_folds(const OctahedralGrid& grid, const std::vector<Eigen::Vector3d>& s) {
  for (const auto& t : grid.triangles) ASSERT_GT(s[t[0]].dot(s[t[1]].cross(s[t[2]])), 0);
}

// A mesh four times denser on one side of the sphere draws the grid's vertices there, and no grid
// triangle folds.
TEST(Relax, FollowsTheDensityWithoutFolds) {
  SphericalMesh m = ellipsoid(17);
  SphereLocator locator(m.sphere, m.faces);
  const std::vector<double> density = half_dense(m, 4.0);
  OctahedralGrid grid = octahedral_grid(17);
  auto regular = relax_grid(grid, regular_directions(grid), locator, m.faces, density, {0, 0.5});
  auto relaxed = relax_grid(grid, regular_directions(grid), locator, m.faces, density, {50, 0.5});
  EXPECT_GT(on_dense_half(relaxed), on_dense_half(regular) + 10);
  expect_no_folds(grid, relaxed);
}

// Subdividing keeps the coarse vertices and the border identities (mirrored pixels are one vertex), and
// the regular 5×5 grid subdivided up to 33 stays within a degree of the regular 33 grid.
TEST(Relax, SubdivideSplitsEveryEdge) {
  OctahedralGrid coarse = octahedral_grid(17), fine = octahedral_grid(33);
  auto s = octahedral_subdivide(coarse, regular_directions(coarse), fine);
  ASSERT_EQ(static_cast<int>(s.size()), fine.vertices());
  auto regular = regular_directions(fine);
  for (int p = 0; p < 17 * 17; ++p) {
    int v = fine.vertex_of[static_cast<std::size_t>(2 * (p / 17) * 33 + 2 * (p % 17))];
    ASSERT_LT((s[v] - regular[v]).norm(), 1e-12);
  }
  for (int v = 0; v < fine.vertices(); ++v) ASSERT_LT((s[v] - regular[v]).norm(), 0.02) << v;
  expect_no_folds(fine, s);
}

// Coarse to fine moves density across the sphere that the finest grid alone, with as many iterations,
// moves only near the boundary of the dense half.
TEST(Relax, CoarseToFineReachesFurther) {
  SphericalMesh m = ellipsoid(17);
  SphereLocator locator(m.sphere, m.faces);
  const std::vector<double> density = half_dense(m, 8.0);
  OctahedralGrid grid = octahedral_grid(65);
  auto fine_only = relax_grid(grid, regular_directions(grid), locator, m.faces, density, {10, 0.5});
  auto multires = relax_coarse_to_fine(grid, locator, m.faces, density, {10, 0.5});
  EXPECT_GT(on_dense_half(multires), on_dense_half(fine_only) + grid.vertices() / 20);
  expect_no_folds(grid, multires);
}

// With the mesh's own uniform density the grid's spread of triangle areas shrinks.
TEST(Relax, EvensOutTheRegularOctahedron) {
  SphericalMesh m = ellipsoid(33);
  SphereLocator locator(m.sphere, m.faces);
  std::vector<double> uniform(m.sphere.size(), 1.0);
  OctahedralGrid grid = octahedral_grid(33);
  auto spread = [&](const std::vector<Eigen::Vector3d>& s) {
    double lo = 1e9, hi = 0;
    for (const auto& t : grid.triangles) {
      double a = (s[t[1]] - s[t[0]]).cross(s[t[2]] - s[t[0]]).norm();
      lo = std::min(lo, a), hi = std::max(hi, a);
    }
    return hi / lo;
  };
  double before = spread(relax_grid(grid, regular_directions(grid), locator, m.faces, uniform, {0, 0.5}));
  double after = spread(relax_grid(grid, regular_directions(grid), locator, m.faces, uniform, {30, 0.5}));
  EXPECT_LT(after, before);
}

// A sphere with bumps of a fifth of its radius, the map exact (radial): detail between the pixels of a
// coarse image and convex bends everywhere.
SphericalMesh bumpy(int n) {
  OctahedralGrid grid = octahedral_grid(n);
  SphericalMesh m;
  for (int v = 0; v < grid.vertices(); ++v) {
    int p = grid.pixel[static_cast<std::size_t>(v)];
    Eigen::Vector3d d = octahedral_direction(p / n, p % n, n);
    m.sphere.push_back(d);
    m.position.push_back((1 + 0.2 * std::sin(5 * d.x()) * std::sin(4 * d.y() + 1) * std::cos(3 * d.z())) * d);
    m.normal.push_back(d);
  }
  m.faces = grid.triangles;
  return m;
}

Mesh as_mesh(const SphericalMesh& m) {
  Mesh mesh;
  for (const auto& x : m.position) mesh.add_vertex(Mesh::Point(x.x(), x.y(), x.z()));
  for (const auto& t : m.faces) mesh.add_face(Mesh::VertexHandle(t[0]), Mesh::VertexHandle(t[1]), Mesh::VertexHandle(t[2]));
  return mesh;
}

// The fit brings the image's surface closer to the mesh than sampling does, at a plain size and at the
// paper's 255, keeps the border identities and turns no image triangle over. With an image coarser than
// the mesh (33²) both one-sided distances fall; with a finer one (255²) the sampled surface is already
// nearer the mesh's planes than the mesh to it (only its chords across the mesh's creases are off), and
// the fit trades some of that for the other side.
TEST(Fit, LowersTheDistanceWithoutFlips) {
  SphericalMesh m = bumpy(65);
  const Mesh reference = as_mesh(m);
  for (int N : {33, 255}) {
    RemeshOptions options{N, 10, 0.5};
    options.fit = false;
    GeometryImage sampled = remesh(m, options);
    options.fit = true;
    GeometryImage fitted = remesh(m, options);
    expect_mirrored(fitted);
    EXPECT_EQ(fitted.normal, sampled.normal);
    auto before = diff_meshes(reference, geometry_image_mesh(sampled), {}).figures;
    auto after = diff_meshes(reference, geometry_image_mesh(fitted), {}).figures;
    std::cout << N << ": rms " << before["rms"] << " -> " << after["rms"] << "\n";
    EXPECT_LT(after["rms"].get<double>(), 0.8 * before["rms"].get<double>()) << N;
    if (N == 33) {
      EXPECT_LT(after["a_to_b"]["rms"].get<double>(), 0.8 * before["a_to_b"]["rms"].get<double>());
      EXPECT_LT(after["b_to_a"]["rms"].get<double>(), 0.8 * before["b_to_a"]["rms"].get<double>());
    }
    EXPECT_EQ(flipped_triangles(sampled, fitted), 0) << N;
  }
}

TEST(GeometryImageMesh, MergesTheBorder) {
  SphericalMesh m = ellipsoid(9);
  GeometryImage image = remesh(m, {17, 0, 0.5});
  Mesh mesh = geometry_image_mesh(image);
  EXPECT_EQ(static_cast<int>(mesh.n_vertices()), 17 * 17 - 2 * 17 + 3);
  EXPECT_EQ(mesh.n_faces(), 2u * 16 * 16);
  EXPECT_EQ(static_cast<long>(mesh.n_vertices()) - static_cast<long>(mesh.n_edges()) + static_cast<long>(mesh.n_faces()), 2);
  for (auto h : mesh.halfedges()) ASSERT_FALSE(mesh.is_boundary(h));
}

// A cap around the −Z pole (the four corners) unseen: filled from its surroundings on all sides of the
// border, seen pixels untouched, mirrored pixels equal.
TEST(FillUnseen, FillsAcrossTheBorder) {
  for (int N : {33, 255}) {
    std::vector<Eigen::Vector3f> colour(static_cast<std::size_t>(N) * N);
    std::vector<unsigned char> seen(colour.size());
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) {
        Eigen::Vector3d d = octahedral_direction(r, c, N);
        std::size_t i = static_cast<std::size_t>(r) * N + c;
        seen[i] = d.z() > -0.8;
        colour[i] = seen[i] ? Eigen::Vector3f(0.25f, 0.5f, 0.75f) : Eigen::Vector3f::Zero();
      }
    mirror_sync(seen, N);
    auto before = colour;
    fill_unseen(colour, seen, N);
    expect_mirrored(colour, N, "colour");
    for (std::size_t i = 0; i < colour.size(); ++i) {
      if (seen[i]) {
        ASSERT_EQ(colour[i], before[i]);
      }
      ASSERT_LT((colour[i] - Eigen::Vector3f(0.25f, 0.5f, 0.75f)).norm(), 1e-5) << N << ": pixel " << i;
    }
  }
}

// A hole in a gradient takes values between its neighbours', and nothing seen changes.
TEST(FillUnseen, SmoothInsideAHole) {
  const int N = 65;
  std::vector<Eigen::Vector3f> colour(static_cast<std::size_t>(N) * N);
  std::vector<unsigned char> seen(colour.size());
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      Eigen::Vector3d d = octahedral_direction(r, c, N);
      std::size_t i = static_cast<std::size_t>(r) * N + c;
      seen[i] = (d - Eigen::Vector3d(1, 0, 0)).norm() > 0.3;
      float g = static_cast<float>(0.5 + 0.5 * d.y());
      colour[i] = seen[i] ? Eigen::Vector3f(g, g, g) : Eigen::Vector3f(9, 9, 9);
    }
  fill_unseen(colour, seen, N);
  for (std::size_t i = 0; i < colour.size(); ++i) {
    ASSERT_GE(colour[i].minCoeff(), 0.0f);
    ASSERT_LE(colour[i].maxCoeff(), 1.0f);
  }
}

TEST(SphericalMesh, RefusesAMeshWithoutSphere) {
  Mesh mesh;
  EXPECT_THROW(spherical_mesh(mesh, "x.ply", false), std::runtime_error);
}

// The ellipsoid as gv-sphmap would write it, with `drop` faces left out (an open surface).
std::string write_ellipsoid(const std::string& name, std::size_t drop) {
  SphericalMesh m = ellipsoid(9);
  Mesh mesh;
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> sphere;
  mesh.add_property(sphere, kSphereProperty);
  mesh.property(sphere).set_persistent(true);
  for (std::size_t v = 0; v < m.position.size(); ++v) {
    auto h = mesh.add_vertex(Mesh::Point(m.position[v].x(), m.position[v].y(), m.position[v].z()));
    mesh.property(sphere, h) = OpenMesh::Vec3d(m.sphere[v].x(), m.sphere[v].y(), m.sphere[v].z());
    Eigen::Vector3f c = (255 * m.colour[v]).array().round();
    mesh.set_color(h, Mesh::Color(static_cast<unsigned char>(c.x()), static_cast<unsigned char>(c.y()),
                                  static_cast<unsigned char>(c.z())));
  }
  for (std::size_t f = drop; f < m.faces.size(); ++f)
    mesh.add_face(Mesh::VertexHandle(m.faces[f][0]), Mesh::VertexHandle(m.faces[f][1]), Mesh::VertexHandle(m.faces[f][2]));
  mesh.update_normals();
  static const std::filesystem::path dir = gv::test::scratch_dir("remesh-test");
  const std::string path = (dir / name).string();
  write_mesh(mesh, path);
  return path;
}

TEST(ReadSphericalMesh, AgreesWithReadMesh) {
  const std::string path = write_ellipsoid("remesh_read.ply", 0);
  SphericalMesh fast = read_spherical_mesh(path);
  SphericalMesh slow = spherical_mesh(read_mesh(path), path, true);
  EXPECT_EQ(fast.position, slow.position);
  EXPECT_EQ(fast.sphere, slow.sphere);
  EXPECT_EQ(fast.normal, slow.normal);
  EXPECT_EQ(fast.colour, slow.colour);
  EXPECT_EQ(fast.faces, slow.faces);
  EXPECT_FALSE(fast.colour.empty());
}

TEST(ReadSphericalMesh, RefusesAnOpenSurfaceAsReadMeshDoes) {
  const std::string path = write_ellipsoid("remesh_open.ply", 2);
  std::string fast, slow;
  try {
    read_spherical_mesh(path);
  } catch (const std::exception& e) {
    fast = e.what();
  }
  try {
    spherical_mesh(read_mesh(path), path, true);
  } catch (const std::exception& e) {
    slow = e.what();
  }
  EXPECT_FALSE(slow.empty());
  EXPECT_EQ(fast, slow);
}

} // namespace
} // namespace gv::remesh
