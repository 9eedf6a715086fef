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
#include "bench/bench_rows.h"
#include "formats/capture.h"
#include "formats/mesh.h"
#include "libshared/camera_colour.h"
#include "libshared/mesh_arrays.h"
#include "libshared/point_mesh_distance.h"
#include "libshared/visual_hull.h"
#include "tools/gv-mc/marching_cubes.h"
#include "tools/gv-mc/surface.h"
#include "tools/gv-photohull/photo_hull.h"

#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using gv::bench::Clock;
using gv::bench::row;

int frame(const std::string& name, const std::string& dir, const std::string& motion, int frame_number, double voxel) {
  const gv::Capture capture(dir);
  const auto& cameras = capture.rig().cameras;
  const std::vector<cv::Mat> images = capture.images(motion, frame_number), masks = capture.masks(motion, frame_number);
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
  const gv::VoxelGrid hull = gv::visual_hull(capture.rig().cameras, masks, hull_options);
  report("hull", hull_clock);
  Clock photo_clock;
  const gv::PhotoHull photo = gv::photo_hull(cameras, images, masks, hull, gv::PhotoHullOptions{});
  report("photohull", photo_clock);
  Clock mesh_clock;
  const gv::Mesh mesh = gv::make_surface(gv::marching_cubes(photo.grid, 0.5f), gv::SurfaceOptions{});
  report("mesh", mesh_clock);
  Clock colour_clock;
  const gv::MeshArrays t = gv::mesh_arrays(mesh);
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
  const gv::MeshArrays mesh = gv::read_raw_mesh(mesh_path), truth = gv::read_raw_mesh(truth_path);
  constexpr int n = 200000;
  const double area = gv::bench::surface_area(mesh);
  const Eigen::MatrixX3d Q = gv::bench::area_samples(mesh, n);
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
