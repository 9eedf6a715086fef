// photohull_bench: the figures of the photo hull (gv-photohull) as rows "name<TAB>value<TAB>unit" on
// stdout, for scripts/bench-reconstruction.
//
//   photohull_bench frame NAME CAPTURE MOTION FRAME VOXEL [THREADS]
//       one frame reconstructed in process, stage by stage, each timed as wall and CPU seconds: the
//       visual hull of the frame's masks at VOXEL metres, the photo hull, Marching Cubes with the
//       smoothed largest component (gv-mc's surface), and the vertex colours from the cameras; then the
//       total, the passes and the voxels carved.
//   photohull_bench ghost NAME MESH TRUTH
//       the area of MESH farther than 10 mm from the TRUTH surface (the hull's bridges over concavities
//       are most of it), in cm², over points spread evenly by area.
#include "formats/capture.h"
#include "formats/mesh.h"
#include "libshared/camera_colour.h"
#include "libshared/point_mesh_distance.h"
#include "tools/gv-hull/visual_hull.h"
#include "tools/gv-mc/marching_cubes.h"
#include "tools/gv-mc/surface.h"
#include "tools/gv-photohull/photo_hull.h"

#include <tbb/global_control.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

void row(const std::string& name, double value, const char* unit) {
  std::printf("%s\t%.6g\t%s\n", name.c_str(), value, unit);
}

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_seconds();
  static double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  double wall_seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(); }
  double cpu_used() const { return cpu_seconds() - cpu; }
};

struct Triangles {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
};

Triangles triangles(const gv::Mesh& mesh) {
  Triangles t;
  t.V.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  t.F.resize(static_cast<Eigen::Index>(mesh.n_faces()), 3);
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    t.V.row(v.idx()) << p[0], p[1], p[2];
  }
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) t.F(f.idx(), k++) = v.idx();
  }
  return t;
}

Triangles read_triangles(const std::string& path) {
  gv::RawMesh raw = gv::read_raw_mesh(path);
  Triangles t;
  t.V.resize(static_cast<Eigen::Index>(raw.points.size()), 3);
  t.F.resize(static_cast<Eigen::Index>(raw.faces.size()), 3);
  for (std::size_t i = 0; i < raw.points.size(); ++i)
    t.V.row(static_cast<Eigen::Index>(i)) << raw.points[i][0], raw.points[i][1], raw.points[i][2];
  for (std::size_t f = 0; f < raw.faces.size(); ++f)
    t.F.row(static_cast<Eigen::Index>(f)) << raw.faces[f][0], raw.faces[f][1], raw.faces[f][2];
  return t;
}

int frame(const std::string& name, const std::string& dir, const std::string& motion, int frame_number, double voxel) {
  const gv::Capture capture(dir);
  const auto& cameras = capture.rig().cameras;
  std::vector<cv::Mat> images, masks;
  for (int c = 0; c < static_cast<int>(cameras.size()); ++c) {
    images.push_back(capture.image(motion, c, frame_number));
    masks.push_back(capture.mask(motion, c, frame_number));
  }
  double total_wall = 0, total_cpu = 0;
  auto report = [&](const std::string& stage, const Clock& clock) {
    const double wall = clock.wall_seconds(), cpu = clock.cpu_used();
    total_wall += wall, total_cpu += cpu;
    row(name + "/" + stage + "_wall", wall, "s");
    row(name + "/" + stage + "_cpu", cpu, "s");
  };

  gv::HullOptions hull_options;
  hull_options.voxel = voxel;
  Clock hull_clock;
  const gv::VoxelGrid hull = gv::visual_hull(capture.rig(), masks, hull_options);
  report("hull", hull_clock);
  Clock photo_clock;
  const gv::PhotoHull photo = gv::photo_hull(cameras, images, masks, hull, gv::PhotoHullOptions{});
  report("photohull", photo_clock);
  Clock mesh_clock;
  const gv::Mesh mesh = gv::make_surface(gv::marching_cubes(photo.grid, 0.5f), gv::SurfaceOptions{});
  report("mesh", mesh_clock);
  Clock colour_clock;
  const Triangles t = triangles(mesh);
  Eigen::MatrixX3d N(t.V.rows(), 3);
  for (auto v : mesh.vertices()) {
    const auto n = mesh.normal(v);
    N.row(v.idx()) << n[0], n[1], n[2];
  }
  gv::CameraColourOptions colour_options;
  colour_options.depth_tolerance = voxel;
  gv::camera_colour(cameras, images, t.V, t.F, t.V, N, colour_options);
  report("colour", colour_clock);
  row(name + "/total_wall", total_wall, "s");
  row(name + "/total_cpu", total_cpu, "s");
  row(name + "/photohull_passes", photo.iterations, "");
  row(name + "/hull_occupied", static_cast<double>(hull.occupied()), "voxels");
  row(name + "/photohull_carved", static_cast<double>(photo.carved), "voxels");
  return 0;
}

int ghost(const std::string& name, const std::string& mesh_path, const std::string& truth_path) {
  const Triangles mesh = read_triangles(mesh_path), truth = read_triangles(truth_path);
  std::vector<double> cumulative(static_cast<std::size_t>(mesh.F.rows()));
  double area = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
    cumulative[static_cast<std::size_t>(f)] = area;
  }
  // A fixed seed, so that every run measures the same points.
  constexpr int n = 200000;
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> unit(0, 1);
  Eigen::MatrixX3d Q(n, 3);
  for (int i = 0; i < n; ++i) {
    const auto f = std::lower_bound(cumulative.begin(), cumulative.end(), unit(random) * area) - cumulative.begin();
    const Eigen::Index face = std::min<Eigen::Index>(f, mesh.F.rows() - 1);
    double u = unit(random), v = unit(random);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d a = mesh.V.row(mesh.F(face, 0)), b = mesh.V.row(mesh.F(face, 1)), c = mesh.V.row(mesh.F(face, 2));
    Q.row(i) = (a + u * (b - a) + v * (c - a)).transpose();
  }
  long far = 0;
  for (const auto& c : gv::PointMeshDistance(truth.V, truth.F).closest(Q)) far += c.squared_distance > 0.01 * 0.01;
  row(name + "/ghost_area", 1e4 * area * static_cast<double>(far) / n, "cm²");
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if ((a.size() == 6 || a.size() == 7) && a[0] == "frame") {
      const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                        a.size() == 7 ? std::stoul(a[6]) : 2);
      return frame(a[1], a[2], a[3], std::stoi(a[4]), std::stod(a[5]));
    }
    if (a.size() == 4 && a[0] == "ghost") return ghost(a[1], a[2], a[3]);
  } catch (const std::exception& e) {
    std::cerr << "photohull_bench: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: photohull_bench frame NAME CAPTURE MOTION FRAME VOXEL [THREADS] | ghost NAME MESH TRUTH\n";
  return 2;
}
