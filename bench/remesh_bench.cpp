// remesh_bench: gv-remesh's figures, as rows "name<TAB>value<TAB>unit" on stdout.
//
//   remesh_bench accuracy NAME REFERENCE SPHERE.ply SIZE ITERATIONS [fit|sampled]
//       the geometry image of SPHERE.ply (a mesh with its "sphere" property) at SIZE with ITERATIONS of
//       Eq. 3 per level, its positions fitted (the default) or sampled, against the REFERENCE mesh with
//       gv-diff's measure (symmetric RMS, PSNR over the reference's diagonal); the remeshing timed in
//       process (wall and CPU seconds).
//   remesh_bench colour NAME CAPTURE MOTION FRAME CAMERA SIZE
//       a gv-synth capture's true surface of the frame (CAPTURE/truth/MOTION/FRAME.ply) mapped by
//       gv-sphmap's stage, so that only the colour is judged: the image coloured from every camera but
//       CAMERA, seen through CAMERA and compared with its photograph over the true mask (PSNR, peak 1);
//       and, for scale, the same with CAMERA among the colouring cameras.
//   remesh_bench speed NAME SPHERE.ply SIZE [CAPTURE MOTION FRAME]
//       gv-remesh's stage in process, phase by phase as the tool runs it (reading the mesh, the sphere
//       locator, Eq. 3's relaxation, the resampling, the fit, decoding the frame's photographs, the colour from
//       the cameras, the EXR write): wall and CPU (user + system, every thread) seconds of each, best of
//       three runs.
//   remesh_bench tips SIZE [GRID_STEP]
//       for the first frame of every gv-synth motion (actor seed 1, skin at GRID_STEP metres, default
//       gv-synth's 0.015), the distance of each limb tip of the true surface to the image's surface, mm.
#include "formats/capture.h"
#include "formats/geometry_image.h"
#include "formats/mesh.h"
#include "libshared/surface_view.h"
#include "tests/remesh/synth_frame.h"
#include "tools/gv-diff/diff.h"
#include "tools/gv-remesh/colour.h"
#include "tools/gv-remesh/fit.h"
#include "tools/gv-remesh/remesh.h"

#include <opencv2/imgcodecs.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

void row(const std::string& name, double value, const char* unit) {
  std::printf("%s\t%.6g\t%s\n", name.c_str(), value, unit);
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec);
}

double cpu_and_system_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int accuracy(const std::vector<std::string>& a) {
  const std::string& name = a[0];
  gv::MeshContents contents;
  gv::Mesh mesh = gv::read_mesh(a[2], &contents);
  auto spherical = gv::remesh::spherical_mesh(mesh, a[2], false);
  gv::remesh::RemeshOptions options;
  options.size = std::stoi(a[3]);
  options.relax_iterations = std::stoi(a[4]);
  if (a.size() > 5) {
    if (a[5] != "fit" && a[5] != "sampled") throw std::runtime_error(a[5] + ": not fit or sampled");
    options.fit = a[5] == "fit";
  }
  const double cpu = cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  gv::GeometryImage image = gv::remesh::remesh(spherical, options);
  row(name + "_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), "s");
  row(name + "_cpu_seconds", cpu_seconds() - cpu, "s");
  auto result = gv::diff_meshes(gv::read_mesh(a[1]), gv::remesh::geometry_image_mesh(image), {});
  row(name + "_psnr", result.figures["psnr"].get<double>(), "dB");
  row(name + "_rms_percent", result.figures["rms_percent"].get<double>(), "% of diagonal");
  return 0;
}

int colour(const std::vector<std::string>& a) {
  const std::string &name = a[0], &dir = a[1], &motion = a[2], &camera = a[4];
  const int frame = std::stoi(a[3]);
  gv::Capture capture(dir);
  const auto& cameras = capture.rig().cameras;
  const int left_out = capture.rig().index(camera, dir);
  const std::string frame_name = gv::Capture::frame_name(frame);
  gv::Mesh truth = gv::read_mesh(dir + "/truth/" + motion + "/" + frame_name + ".ply");
  std::vector<gv::sphmap::Vec3> sphere = gv::sphmap::spherical_map(truth);
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> handle;
  if (!truth.get_property_handle(handle, gv::kSphereProperty)) truth.add_property(handle, gv::kSphereProperty);
  for (auto v : truth.vertices()) truth.property(handle, v) = sphere[static_cast<std::size_t>(v.idx())];
  gv::remesh::RemeshOptions options;
  options.size = std::stoi(a[5]);
  gv::GeometryImage image = gv::remesh::remesh(gv::remesh::spherical_mesh(truth, dir, false), options);
  const std::vector<cv::Mat> images = capture.images(motion, frame);
  cv::Mat mask = cv::imread(dir + "/truth/" + motion + "/mask/" + camera + "/" + frame_name + ".png", cv::IMREAD_GRAYSCALE);
  const cv::Mat& photo = images[static_cast<std::size_t>(left_out)];
  for (bool leave_out : {true, false}) {
    gv::GeometryImage coloured = image;
    gv::remesh::colour_from_cameras(coloured, cameras, images, leave_out ? left_out : -1);
    const gv::SurfaceView view =
        gv::render_surface(cameras[static_cast<std::size_t>(left_out)], gv::geometry_image_arrays(coloured));
    const double psnr = gv::masked_psnr(view, photo, mask);
    row(name + (leave_out ? "_left_out_psnr" : "_included_psnr"), psnr, "dB");
  }
  return 0;
}

// Wall and CPU seconds of each phase, the smallest of the runs.
class Phases {
public:
  template <class F> auto time(const std::string& name, F&& f) {
    const double cpu = cpu_and_system_seconds();
    const auto start = std::chrono::steady_clock::now();
    auto finish = [&] {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double used = cpu_and_system_seconds() - cpu;
      auto [it, fresh] = best_.try_emplace(name, wall, used);
      if (fresh) order_.push_back(name);
      it->second = {std::min(it->second.first, wall), std::min(it->second.second, used)};
    };
    if constexpr (std::is_void_v<decltype(f())>) {
      f();
      finish();
    } else {
      auto result = f();
      finish();
      return result;
    }
  }
  void print(const std::string& prefix) const {
    double wall = 0, cpu = 0;
    for (const auto& name : order_) {
      const auto& [w, c] = best_.at(name);
      row(prefix + "_" + name + "_seconds", w, "s");
      row(prefix + "_" + name + "_cpu_seconds", c, "s");
      wall += w;
      cpu += c;
    }
    row(prefix + "_total_seconds", wall, "s");
    row(prefix + "_total_cpu_seconds", cpu, "s");
  }

private:
  std::map<std::string, std::pair<double, double>> best_;
  std::vector<std::string> order_;
};

int speed(const std::vector<std::string>& a) {
  const std::string& name = a[0];
  gv::remesh::RemeshOptions options;
  options.size = std::stoi(a[2]);
  const bool colour = a.size() == 6;
  const std::string output = std::filesystem::temp_directory_path() / ("remesh_bench_" + std::to_string(getpid()) + ".exr");
  Phases phases;
  std::size_t faces = 0;
  for (int run = 0; run < 3; ++run) {
    auto mesh = phases.time("read", [&] { return gv::remesh::read_spherical_mesh(a[1]); });
    faces = mesh.faces.size();
    auto locator = phases.time("index", [&] { return std::make_unique<gv::SphereLocator>(mesh.sphere, mesh.faces); });
    auto direction = phases.time("relax", [&] { return gv::remesh::image_directions(mesh, *locator, options); });
    auto image = phases.time("resample", [&] { return gv::remesh::resample(mesh, *locator, direction, options.size); });
    phases.time("fit", [&] { if (options.fit) gv::remesh::fit_positions(mesh, direction, image, options.fitting); });
    if (colour) {
      gv::Capture capture(a[3]);
      const int frame = std::stoi(a[5]);
      auto images = phases.time("images", [&] { return capture.images(a[4], frame); });
      phases.time("colour", [&] { gv::remesh::colour_from_cameras(image, capture.rig().cameras, images); });
    }
    phases.time("write", [&] { gv::write_geometry_image(image, output); });
  }
  std::filesystem::remove(output);
  row(name + "_faces", static_cast<double>(faces), "faces");
  phases.print(name);
  return 0;
}

int tips(const std::vector<std::string>& a) {
  gv::remesh::RemeshOptions options;
  options.size = std::stoi(a[0]);
  const double step = a.size() > 1 ? std::stod(a[1]) : 0.015;
  gv::synth::Actor actor = gv::synth::make_actor(1, step);
  auto tips = gv::remesh::testing::limb_tips(actor);
  std::vector<double> worst(tips.size(), 0.0);
  for (const auto& motion : gv::synth::motion_names()) {
    gv::Mesh frame = gv::remesh::testing::mapped_frame(actor, motion);
    gv::GeometryImage image = gv::remesh::remesh(gv::remesh::spherical_mesh(frame, motion, false), options);
    auto d = gv::remesh::testing::tip_distances(frame, tips, image);
    for (std::size_t t = 0; t < tips.size(); ++t) {
      row("tip_" + motion + "_" + tips[t].name, 1000 * d[t], "mm");
      worst[t] = std::max(worst[t], d[t]);
    }
  }
  for (std::size_t t = 0; t < tips.size(); ++t) row("tip_worst_" + tips[t].name, 1000 * worst[t], "mm");
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if ((args.size() == 6 || args.size() == 7) && args[0] == "accuracy") return accuracy({args.begin() + 1, args.end()});
    if (args.size() == 7 && args[0] == "colour") return colour({args.begin() + 1, args.end()});
    if ((args.size() == 4 || args.size() == 7) && args[0] == "speed") return speed({args.begin() + 1, args.end()});
    if ((args.size() == 2 || args.size() == 3) && args[0] == "tips") return tips({args.begin() + 1, args.end()});
  } catch (const std::exception& e) {
    std::cerr << "remesh_bench: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: remesh_bench accuracy NAME REFERENCE SPHERE.ply SIZE ITERATIONS [fit|sampled]\n"
               "       remesh_bench colour NAME CAPTURE MOTION FRAME CAMERA SIZE\n"
               "       remesh_bench speed NAME SPHERE.ply SIZE [CAPTURE MOTION FRAME]\n"
               "       remesh_bench tips SIZE [GRID_STEP]\n";
  return 2;
}
