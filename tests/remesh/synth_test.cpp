// gv-remesh on gv-synth's actor, where the truth is known: the colour of a geometry image judged through
// a camera left out of the colouring, and the tips of the limbs kept by the image. The true surface is
// mapped (gv-sphmap's stage) so that the geometry is exact and only the resampling is tested. Small sizes
// keep the test to seconds; remesh_bench measures the full figures.
#include "formats/capture.h"
#include "formats/mesh.h"
#include "libshared/octahedral.h"
#include "libshared/surface_view.h"
#include "tests/remesh/synth_frame.h"
#include "tools/gv-remesh/colour.h"
#include "tools/gv-remesh/truth_material.h"
#include "tools/gv-synth/synth.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <unistd.h>

namespace gv::remesh {
namespace {

namespace fs = std::filesystem;

// A mesh whose "sphere" property gv-sphmap's stage fills.
Mesh with_sphere(Mesh mesh) {
  std::vector<sphmap::Vec3> sphere = sphmap::spherical_map(mesh);
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> handle;
  if (!mesh.get_property_handle(handle, kSphereProperty)) mesh.add_property(handle, kSphereProperty);
  for (auto v : mesh.vertices()) mesh.property(handle, v) = sphere[static_cast<std::size_t>(v.idx())];
  return mesh;
}

// One walk frame filmed at 240×192, coloured into a 129² image from nine cameras, seen through the
// tenth: the rendering matches that camera's photograph over the true mask. Measured 23.7 dB at this
// small size (remesh_bench colour: 31.2 dB at 720×576 and 257²); the floor is just under.
TEST(Colour, LeftOutCameraAgreesWithItsPhotograph) {
  const fs::path dir = fs::temp_directory_path() / ("gv-remesh-colour-" + std::to_string(getpid()));
  synth::SynthOptions o;
  o.output = dir.string();
  o.width = 240, o.height = 192;
  o.frames = 1;
  o.motions = {"walk"};
  o.grid_step = 0.02;
  o.supersampling = 2;
  synth::synthesize(o);
  Capture capture(dir.string());
  const auto& cameras = capture.rig().cameras;
  const int left_out = capture.rig().index("cam03");
  std::vector<cv::Mat> images;
  for (int c = 0; c < static_cast<int>(cameras.size()); ++c) images.push_back(capture.image("walk", c, 0));
  cv::Mat mask = cv::imread((dir / "truth/walk/mask/cam03/0000.png").string(), cv::IMREAD_GRAYSCALE);
  Mesh truth = with_sphere(read_mesh((dir / "truth/walk/0000.ply").string()));
  fs::remove_all(dir);

  RemeshOptions options;
  options.size = 129;
  GeometryImage image = remesh(spherical_mesh(truth, "truth", false), options);
  colour_from_cameras(image, cameras, images, left_out);
  const SurfaceView view = render_surface(cameras[static_cast<std::size_t>(left_out)], geometry_image_arrays(image));
  const double psnr = masked_psnr(view, images[static_cast<std::size_t>(left_out)], mask);
  std::cout << "left-out camera PSNR " << psnr << " dB\n";
  EXPECT_GT(psnr, 23.0);
}

// Every limb tip of the true surface (fingertips, toes, the crown) lies on the 257² image's surface, on
// the first frame of the motions that reach furthest, within 1 cm (measured worst 2.6 mm with the fitted
// positions, 7.8 mm sampled, the left hand of the kick, on this 2 cm skin that keeps the test short;
// remesh_bench tips measures every motion on gv-synth's own 1.5 cm skin: worst 1.3 mm fitted, the left
// foot, and 3.9 mm sampled, the left hand of the walk).
TEST(LimbTips, NoneLost) {
  synth::Actor actor = synth::make_actor(1, 0.02);
  auto tips = testing::limb_tips(actor);
  RemeshOptions options;
  options.size = 257;
  for (const char* motion : {"walk", "jog", "kick"}) {
    Mesh frame = testing::mapped_frame(actor, motion);
    GeometryImage image = remesh(spherical_mesh(frame, motion, false), options);
    auto d = testing::tip_distances(frame, tips, image);
    for (std::size_t t = 0; t < tips.size(); ++t) {
      std::cout << motion << " " << tips[t].name << " " << 1000 * d[t] << " mm\n";
      EXPECT_LT(d[t], 0.01) << motion << " " << tips[t].name;
    }
  }
}

// The image of a true surface carries its material coordinates; given back from the same truth by nearest
// point (what a reconstructed surface's image gets), they agree, and pixels pushed off the surface by
// more than 2 cm, as a hull's phantoms are, are the ones counted apart. Measured mean 2.0 mm at this 65²
// size: the fitted positions leave the mesh between its samples, and a few pixels in the fingers find the
// neighbouring finger nearer (max 25 mm).
TEST(Material, CarriedAndTakenFromTruth) {
  synth::Actor actor = synth::make_actor(1, 0.02);
  Mesh frame = testing::mapped_frame(actor, "walk");
  RemeshOptions options;
  options.size = 65;
  GeometryImage image = remesh(spherical_mesh(frame, "walk", false), options);
  const auto carried = vector_channels(image, "M");
  ASSERT_EQ(carried.size(), image.position.size());
  for (std::size_t i = 0; i < carried.size(); ++i)
    ASSERT_EQ(carried[i], carried[static_cast<std::size_t>(octahedral_mirror(static_cast<int>(i), 65))]);

  const fs::path truth = fs::temp_directory_path() / ("gv-remesh-material-" + std::to_string(getpid()) + ".ply");
  write_mesh(frame, truth.string());
  const MeshArrays raw = read_raw_mesh(truth.string());
  fs::remove(truth);
  GeometryImage taken = image;
  const std::vector<std::size_t> phantoms = {32 * 65 + 32, 20 * 65 + 40, 40 * 65 + 12};
  for (std::size_t p : phantoms) taken.position[p] += 0.05f * taken.normal[p];
  TruthMaterial report = material_from_truth(taken, raw, "truth");
  EXPECT_EQ(report.far, static_cast<long>(phantoms.size()));
  const auto given = vector_channels(taken, "M");
  const auto& distance = taken.channels.at("M.distance");
  double sum = 0, worst = 0;
  long near = 0;
  for (std::size_t i = 0; i < given.size(); ++i) {
    if (distance[i] > 0.02f) {
      EXPECT_NE(std::find(phantoms.begin(), phantoms.end(), i), phantoms.end()) << i;
      continue;
    }
    double e = (given[i] - carried[i]).norm();
    sum += e, worst = std::max(worst, e), ++near;
  }
  std::cout << "material from truth against carried: mean " << 1000 * sum / near << " mm, max " << 1000 * worst << " mm\n";
  EXPECT_LT(sum / near, 0.003);
  EXPECT_LT(report.mean_distance, 0.002);
}

} // namespace
} // namespace gv::remesh
