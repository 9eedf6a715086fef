// reconstruction_bench: the figures of the reconstruction stages (gv-hull, gv-mc), as rows
// "name<TAB>value<TAB>unit" on stdout, for scripts/bench-reconstruction.
//
//   reconstruction_bench distance NAME MESH TRUTH
//       distances from MESH to the TRUTH surface and back, in millimetres (world in metres): mean and
//       95th percentile each way, over points spread evenly by area on each surface.
//   reconstruction_bench iou NAME CAPTURE MOTION FRAME MESH
//       MESH rasterised into every camera of the capture and compared with the frame's masks: mean,
//       lowest and highest intersection over union.
//   reconstruction_bench colour NAME CAPTURE MOTION FRAME MESH [PICTURE]
//       the vertex colours gv-mc gives MESH, judged camera by camera: the mesh coloured from all the
//       other cameras, seen through the one left out and compared with its photograph over its mask
//       (PSNR, peak 1: mean and lowest over the cameras), and the same with every camera colouring; with
//       PICTURE, the first camera's photograph beside the left-out view as a PNG.
//   reconstruction_bench carve NAME CAPTURE MOTION FRAME VOXEL OUTDIR [THREADS]
//       the visual hull of the frame at VOXEL metres and its Marching Cubes surface, timed in process
//       on THREADS threads (wall and CPU seconds, the quickest of three runs), with the dense occupancy
//       (OUTDIR/occupancy.npy, float32 z×y×x) and the scene (OUTDIR/scene.json: grid placement, cameras,
//       mask files) written for the peer programs. The rows say what each time holds: the masks' PNG
//       decoding (gv_read_masks), the hull from masks in memory with the box from the silhouette cones
//       (gv_hull_masks_in_memory, the figure beside Open3D's carve, whose masks are in memory too and
//       whose grid is made beforehand), that box alone and the carve in a given box, writing the VDB,
//       and Marching Cubes on the dense grid (gv_marching_cubes, beside VTK's flying edges).
#include "bench/bench_rows.h"
#include "formats/capture.h"
#include "formats/mesh.h"
#include "formats/voxel_volume.h"
#include "libshared/parallel_for.h"
#include "libshared/point_mesh_distance.h"
#include "libshared/surface_view.h"
#include "libshared/visual_hull.h"
#include "tools/gv-mc/genus_zero.h"
#include "tools/gv-mc/marching_cubes.h"
#include "tools/gv-mc/surface.h"
#include "tools/gv-mc/vertex_colour.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using gv::bench::area_samples;
using gv::bench::Clock;
using gv::bench::row;

// Distances in millimetres from the samples of `from` to the surface `to`, sorted.
std::vector<double> distances_mm(const gv::MeshArrays& from, const gv::MeshArrays& to) {
  gv::PointMeshDistance surface(to.V, to.F);
  std::vector<double> d;
  for (const auto& c : surface.closest(area_samples(from, 200000))) d.push_back(1000 * std::sqrt(c.squared_distance));
  std::sort(d.begin(), d.end());
  return d;
}

void print_distances(const std::string& name, const std::vector<double>& d) {
  double sum = 0;
  for (double x : d) sum += x;
  row(name + "_mean", sum / static_cast<double>(d.size()), "mm");
  row(name + "_p95", d[static_cast<std::size_t>(0.95 * static_cast<double>(d.size() - 1))], "mm");
}

int distance(const std::string& name, const std::string& mesh, const std::string& truth) {
  const gv::MeshArrays a = gv::read_raw_mesh(mesh), b = gv::read_raw_mesh(truth);
  print_distances(name + "/mesh_to_truth", distances_mm(a, b));
  print_distances(name + "/truth_to_mesh", distances_mm(b, a));
  return 0;
}

int iou(const std::string& name, const std::string& dir, const std::string& motion, int frame,
        const std::string& mesh) {
  const gv::Capture capture(dir);
  const gv::Mesh surface = gv::read_mesh(mesh);
  const auto& cameras = capture.rig().cameras;
  std::vector<double> ratio(cameras.size());
  gv::parallel_for(cameras.size(), [&](std::size_t c) {
    const cv::Mat mask = capture.mask(motion, static_cast<int>(c), frame) >= 128;
    const cv::Mat drawn = gv::render_mesh(cameras[c], surface).covered;
    const double both = cv::countNonZero(mask & drawn), either = cv::countNonZero(mask | drawn);
    ratio[c] = either > 0 ? both / either : 1;
  });
  double sum = 0;
  for (double r : ratio) sum += r;
  row(name + "/iou_mean", sum / static_cast<double>(ratio.size()), "");
  row(name + "/iou_min", *std::min_element(ratio.begin(), ratio.end()), "");
  row(name + "/iou_max", *std::max_element(ratio.begin(), ratio.end()), "");
  return 0;
}

int colour(const std::string& name, const std::string& dir, const std::string& motion, int frame,
           const std::string& path, const std::string& picture) {
  const gv::Capture capture(dir);
  const auto& cameras = capture.rig().cameras;
  const std::vector<cv::Mat> images = capture.images(motion, frame), masks = capture.masks(motion, frame);
  const gv::Mesh mesh = gv::read_mesh(path);
  // The mesh coloured by every camera but `left_out` (−1: by all of them).
  auto coloured_without = [&](int left_out) {
    gv::Mesh coloured = mesh;
    std::vector<cv::Mat> others = images;
    if (left_out >= 0) others[static_cast<std::size_t>(left_out)] = cv::Mat();
    gv::colour_vertices(coloured, cameras, others);
    return coloured;
  };
  const gv::Mesh by_all = coloured_without(-1);
  for (bool leave_out : {true, false}) {
    std::vector<double> psnr(cameras.size());
    // One camera at a time (colour_vertices runs its cameras in parallel itself).
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      const gv::SurfaceView view = leave_out ? gv::render_mesh(cameras[c], coloured_without(static_cast<int>(c)))
                                             : gv::render_mesh(cameras[c], by_all);
      psnr[c] = gv::masked_psnr(view, images[c], masks[c] >= 128);
      if (leave_out && c == 0 && !picture.empty()) {
        cv::Mat seen;
        view.colour.convertTo(seen, CV_8UC3, 255);
        cv::cvtColor(seen, seen, cv::COLOR_RGB2BGR);
        cv::Mat pair;
        cv::hconcat(images[c], seen, pair);
        if (!cv::imwrite(picture, pair)) throw std::runtime_error(picture + ": cannot write");
      }
    }
    double sum = 0;
    for (double p : psnr) sum += p;
    const std::string kind = leave_out ? "/left_out_psnr" : "/all_cameras_psnr";
    row(name + kind + "_mean", sum / static_cast<double>(psnr.size()), "dB");
    row(name + kind + "_min", *std::min_element(psnr.begin(), psnr.end()), "dB");
  }
  return 0;
}

void write_npy(const gv::VoxelGrid& grid, const std::string& path) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(grid.dims.z()) +
                       ", " + std::to_string(grid.dims.y()) + ", " + std::to_string(grid.dims.x()) + "), }";
  // NumPy's format 1.0: magic, version, a little-endian header length, the header padded to 64 bytes.
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  const auto length = static_cast<std::uint16_t>(header.size());
  out.write("\x93NUMPY\x01\x00", 8);
  out.put(static_cast<char>(length & 0xff)).put(static_cast<char>(length >> 8));
  out << header;
  out.write(reinterpret_cast<const char*>(grid.value.data()), static_cast<std::streamsize>(grid.value.size() * 4));
}

nlohmann::json scene(const gv::Capture& capture, const std::string& motion, int frame, const gv::VoxelGrid& grid) {
  nlohmann::json j;
  j["origin"] = {grid.origin.x(), grid.origin.y(), grid.origin.z()};
  j["voxel"] = grid.voxel;
  j["dims"] = {grid.dims.x(), grid.dims.y(), grid.dims.z()};
  for (std::size_t c = 0; c < capture.rig().cameras.size(); ++c) {
    const auto& cam = capture.rig().cameras[c];
    nlohmann::json k;
    k["width"] = cam.width;
    k["height"] = cam.height;
    k["K"] = {cam.K(0, 0), cam.K(1, 1), cam.K(0, 2), cam.K(1, 2)};
    k["R"] = {cam.R(0, 0), cam.R(0, 1), cam.R(0, 2), cam.R(1, 0), cam.R(1, 1), cam.R(1, 2),
              cam.R(2, 0), cam.R(2, 1), cam.R(2, 2)};
    k["t"] = {cam.t.x(), cam.t.y(), cam.t.z()};
    k["mask"] = std::filesystem::absolute(capture.mask_path(motion, static_cast<int>(c), frame)).string();
    j["cameras"].push_back(k);
  }
  return j;
}

// Rows NAME_wall and NAME_cpu of the quickest of three runs of f, as the peers' figures are: on a shared
// machine the other work would otherwise dominate stages that take a fraction of a second.
template <class F> void best_of(const std::string& name, F&& f) {
  double wall = INFINITY, cpu = 0;
  for (int run = 0; run < 3; ++run) {
    Clock clock;
    f();
    const double w = clock.wall_seconds(), c = clock.cpu_used();
    if (w < wall) wall = w, cpu = c;
  }
  row(name + "_wall", wall, "s");
  row(name + "_cpu", cpu, "s");
}

int carve(const std::string& name, const std::string& dir, const std::string& motion, int frame, double voxel,
          const std::string& out) {
  std::filesystem::create_directories(out);
  const gv::Capture capture(dir);
  std::vector<cv::Mat> masks;
  best_of(name + "/gv_read_masks", [&] { masks = capture.masks(motion, frame); });
  gv::HullOptions options;
  options.voxel = voxel;
  // The whole of visual_hull, which the peer's row is compared with, then its phases apart: the box
  // from the silhouette cones, then the carve in that box.
  gv::VoxelGrid hull;
  best_of(name + "/gv_hull_masks_in_memory", [&] { hull = gv::visual_hull(capture.rig().cameras, masks, options); });
  gv::HullOptions boxed = options;
  best_of(name + "/gv_hull_box", [&] { boxed.box = gv::silhouette_box(capture.rig().cameras, masks, 0, true); });
  best_of(name + "/gv_hull_carve_in_box", [&] { gv::visual_hull(capture.rig().cameras, masks, boxed); });
  best_of(name + "/gv_hull_write_vdb", [&] { gv::write_volume(gv::volume_from_grid(hull), out + "/hull.vdb"); });
  row(name + "/voxels", static_cast<double>(hull.value.size()), "");
  row(name + "/occupied", static_cast<double>(hull.occupied()), "");
  gv::TriangleSoup soup;
  best_of(name + "/gv_marching_cubes", [&] { soup = gv::marching_cubes(hull, 0.5f); });
  // gv-mc's genus-0 repair of the same occupancy, which the peer does not do, timed apart.
  gv::VoxelGrid repaired = hull;
  Clock genus_clock;
  gv::make_genus_zero(repaired, 0.5f);
  genus_clock.report(name + "/genus0");
  Clock surface_clock;
  const gv::Mesh mesh = gv::make_surface(soup, gv::SurfaceOptions{});
  surface_clock.report(name + "/surface");
  row(name + "/triangles", static_cast<double>(soup.triangles.size()), "");
  write_npy(hull, out + "/occupancy.npy");
  std::ofstream(out + "/scene.json") << scene(capture, motion, frame, hull).dump(1) << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.size() == 4 && a[0] == "distance") return distance(a[1], a[2], a[3]);
    if (a.size() == 6 && a[0] == "iou") return iou(a[1], a[2], a[3], std::stoi(a[4]), a[5]);
    if ((a.size() == 6 || a.size() == 7) && a[0] == "colour")
      return colour(a[1], a[2], a[3], std::stoi(a[4]), a[5], a.size() == 7 ? a[6] : "");
    if ((a.size() == 7 || a.size() == 8) && a[0] == "carve") {
      const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                        a.size() == 8 ? std::stoul(a[7]) : 2);
      return carve(a[1], a[2], a[3], std::stoi(a[4]), std::stod(a[5]), a[6]);
    }
  } catch (const std::exception& e) {
    std::cerr << "reconstruction_bench: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: reconstruction_bench distance NAME MESH TRUTH | iou NAME CAPTURE MOTION FRAME MESH |"
               " colour NAME CAPTURE MOTION FRAME MESH [PICTURE] | carve NAME CAPTURE MOTION FRAME VOXEL OUTDIR [THREADS]\n";
  return 2;
}
