// gv-remesh SPHERE.ply -o FRAME.exr: the spherically parameterized mesh as an octahedral geometry image
// (the paper's §3.3).
#include "formats/capture.h"
#include "formats/geometry_image.h"
#include "formats/mesh.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "tools/gv-remesh/colour.h"
#include "tools/gv-remesh/remesh.h"
#include "tools/gv-remesh/truth_material.h"

#include <sstream>

namespace {

struct Options {
  std::string input, output, ply;
  std::string capture, motion, exclude_camera, material_from;
  int frame = -1;
  gv::remesh::RemeshOptions remesh;
};

int run(const Options& o) {
  if (!gv::remesh::valid_size(o.remesh.size))
    throw gv::UsageError("--size " + std::to_string(o.remesh.size) + ": not 2^k+1 (3 ... 4097) or 255");
  if (!(o.remesh.fitting.lambda > 0 && o.remesh.fitting.lambda < 1e6))
    throw gv::UsageError("--fit-lambda " + (std::ostringstream() << o.remesh.fitting.lambda).str() + ": not in (0, 1e6)");
  if (o.output.empty() && o.ply.empty()) throw gv::UsageError("nothing to write: give -o or --ply");
  if (!o.capture.empty() && (o.motion.empty() || o.frame < 0))
    throw gv::UsageError("--capture needs --motion and --frame");
  gv::remesh::SphericalMesh mesh;
  {
    gv::Timer timer("read");
    mesh = gv::remesh::read_spherical_mesh(o.input);
  }
  gv::GeometryImage image = gv::remesh::remesh(mesh, o.remesh);
  auto& s = gv::stats();
  if (!o.capture.empty()) {
    gv::Timer timer("images");
    gv::Capture capture(o.capture);
    const auto& cameras = capture.rig().cameras;
    int exclude = o.exclude_camera.empty() ? -1 : capture.rig().index(o.exclude_camera, o.capture);
    std::vector<cv::Mat> images = capture.images(o.motion, o.frame, exclude);
    timer.stop();
    gv::Timer colour_timer("colour");
    long seen = gv::remesh::colour_from_cameras(image, cameras, images, exclude);
    s["pixels_seen"] = seen;
  }
  if (!o.material_from.empty()) {
    gv::Timer timer("material");
    auto truth = gv::read_raw_mesh(o.material_from);
    auto report = gv::remesh::material_from_truth(image, truth, o.material_from);
    s["material_far_pixels"] = report.far;
    s["material_mean_distance"] = report.mean_distance;
    gv::note(o.material_from + ": " + std::to_string(report.far) + " pixels farther than 2 cm from the truth");
  }
  s["vertices"] = mesh.position.size();
  s["faces"] = mesh.faces.size();
  s["size"] = image.size;
  gv::Timer timer("write");
  if (!o.output.empty()) gv::write_geometry_image(image, o.output);
  if (!o.ply.empty()) gv::write_mesh(gv::remesh::geometry_image_mesh(image), o.ply, !image.colour.empty());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-remesh", "Resample a spherically parameterized mesh onto a relaxed subdivided octahedron "
                           "and unfold it into a geometry image (Starck et al. Sec. 3.3, Eq. 3).");
  Options o;
  auto& app = cli.app();
  app.add_option("SPHERE", o.input, "The mesh with its \"sphere\" property (gv-sphmap's output)")->required();
  app.add_option("-o,--output", o.output, "The geometry image (EXR)");
  app.add_option("--ply", o.ply, "Also write the image's surface as a mesh (PLY), mirrored border pixels merged");
  app.add_option("--size", o.remesh.size, "Image size N: 2^k+1, or 255 (sampled through the 257 grid)")
      ->capture_default_str();
  app.add_option("--relax-iterations", o.remesh.relax_iterations,
                 "Iterations of the density-weighted Laplacian (Eq. 3) at each level, coarse to fine")
      ->capture_default_str()->check(CLI::Range(0, 100000));
  app.add_option("--relax-step", o.remesh.relax_step, "Fraction of the Laplacian step taken per iteration")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--density-power", o.remesh.density_power,
                 "Target density D_0 = (the mesh's density)^P: 1 the paper's, 0 uniform on the sphere")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_flag_callback("--no-fit", [&o] { o.remesh.fit = false; },
               "Sample every pixel's position on the mesh (the paper's image) instead of fitting the positions "
               "to the mesh by least squares");
  app.add_option("--fit-lambda", o.remesh.fitting.lambda,
                 "Weight of the fit's membrane term, relative to the mesh's area per pixel")
      ->capture_default_str();
  app.add_option("--fit-samples", o.remesh.fitting.samples_per_pixel,
                 "Points the fit samples on the mesh's faces, per pixel (besides the mesh's vertices)")
      ->capture_default_str()->check(CLI::Range(0.1, 1000.0));
  app.add_option("--capture", o.capture, "Colour each pixel from this capture tree's cameras");
  app.add_option("--motion", o.motion, "With --capture, the motion");
  app.add_option("--frame", o.frame, "With --capture, the frame")->check(CLI::Range(0, 1000000));
  app.add_option("--material-from", o.material_from,
                 "Give each pixel the material coordinate (M.X M.Y M.Z) of the nearest point of this true "
                 "surface (gv-synth's truth/MOTION/FRAME.ply), its distance in M.distance");
  app.add_option("--exclude-camera", o.exclude_camera, "With --capture, leave this camera out (to judge the colour)");
  return cli.run(argc, argv, [&] { return run(o); });
}
