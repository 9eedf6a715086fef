// Coloured meshes of the real static sets in ../shared/data (skipped when absent): the visual hull from
// the set's own silhouettes (Tsinghua) or from gv-key's dark-backdrop rule (the Middlebury temple on
// black cloth), meshed, coloured from the cameras, and judged through cameras left out of the colouring:
// the mesh must cover the camera's mask (IoU) and its colours must match the photograph (PSNR over the
// mask) better than one flat colour does. scripts/bench-reconstruction measures every camera; here three
// are left out, and the floors sit just under what they give (Tsinghua IoU 0.971, PSNR 20.25 dB against
// 11.59 flat; temple 0.825, 17.55 dB against 15.76).
#include "formats/capture.h"
#include "libshared/surface_view.h"
#include "libshared/visual_hull.h"
#include "tools/gv-import/import.h"
#include "tools/gv-key/key.h"
#include "tools/gv-mc/marching_cubes.h"
#include "tools/gv-mc/surface.h"
#include "tools/gv-mc/vertex_colour.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(GV_SOURCE_DIR) / "../shared/data";

struct Judged {
  double iou = 0, psnr = 0, flat_psnr = 0; // means over the cameras left out
};

// Colours `mesh` without each of `left_out` in turn and compares what that camera sees with its image.
Judged judge(const gv::Capture& capture, const gv::Mesh& mesh, const std::vector<cv::Mat>& images,
             const std::vector<cv::Mat>& masks, const std::vector<int>& left_out) {
  Judged j;
  for (int c : left_out) {
    const auto k = static_cast<std::size_t>(c);
    const gv::Camera& camera = capture.rig().cameras[k];
    std::vector<cv::Mat> others = images;
    others[k] = cv::Mat();
    gv::Mesh coloured = mesh;
    gv::colour_vertices(coloured, capture.rig().cameras, others);
    const gv::SurfaceView view = gv::render_mesh(camera, coloured);
    const cv::Mat mask = masks[k] >= 128;
    j.iou += cv::countNonZero(mask & view.covered) / double(cv::countNonZero(mask | view.covered));
    j.psnr += gv::masked_psnr(view, images[k], mask);
    // The same surface in the photograph's mean colour over the mask.
    const cv::Scalar mean = cv::mean(images[k], mask);
    auto byte = [&](int channel) { return static_cast<unsigned char>(std::lround(mean[channel])); };
    for (auto v : coloured.vertices()) coloured.set_color(v, gv::Mesh::Color(byte(2), byte(1), byte(0)));
    j.flat_psnr += gv::masked_psnr(gv::render_mesh(camera, coloured), images[k], mask);
  }
  const double n = static_cast<double>(left_out.size());
  j.iou /= n, j.psnr /= n, j.flat_psnr /= n;
  return j;
}

gv::Capture import(const std::string& set, const fs::path& dir) {
  gv::ImportOptions options;
  options.dataset = data / set;
  options.capture = dir;
  gv::import_dataset(options);
  return gv::Capture(dir);
}

gv::Mesh mesh_of(const gv::VoxelGrid& hull) {
  return gv::make_surface(gv::marching_cubes(hull, 0.5f), gv::SurfaceOptions{});
}

} // namespace

TEST(RealReconstruction, TsinghuaColouredMeshMatchesLeftOutCameras) {
  if (!fs::exists(data / "tsinghua_dome_wd2/images")) GTEST_SKIP() << "needs ../shared/data/tsinghua_dome_wd2";
  const fs::path dir = fs::temp_directory_path() / ("gv-real-tsinghua-" + std::to_string(::getpid()));
  const gv::Capture capture = import("tsinghua_dome_wd2", dir);
  const std::vector<cv::Mat> images = capture.images("static", 0), masks = capture.masks("static", 0);
  gv::HullOptions hull;
  hull.voxel = 0.1; // 1 cm (the set's units are decimetres), as gv-hull --voxel 0.01 gives
  const gv::Mesh mesh = mesh_of(gv::visual_hull(capture.rig().cameras, masks, hull));
  fs::remove_all(dir);

  const Judged j = judge(capture, mesh, images, masks, {0, 7, 14});
  std::printf("Tsinghua, cameras 0, 7, 14 left out: IoU %.4f, PSNR %.2f dB (one flat colour: %.2f dB)\n", j.iou,
              j.psnr, j.flat_psnr);
  EXPECT_GE(j.iou, 0.94);
  EXPECT_GE(j.psnr, 19.0);
  EXPECT_GE(j.psnr, j.flat_psnr + 5);
}

TEST(RealReconstruction, TempleColouredMeshMatchesLeftOutCameras) {
  if (!fs::exists(data / "middlebury_templeSparseRing/images"))
    GTEST_SKIP() << "needs ../shared/data/middlebury_templeSparseRing";
  const fs::path dir = fs::temp_directory_path() / ("gv-real-temple-" + std::to_string(::getpid()));
  const gv::Capture capture = import("middlebury_templeSparseRing", dir);
  const std::vector<cv::Mat> images = capture.images("static", 0);
  fs::remove_all(dir);
  // Masks as scripts/bench-reconstruction makes them: gv-key's dark-backdrop rule alone.
  gv::key::KeyOptions key;
  key.dark = 0.12;
  key.iterations = 0;
  std::vector<cv::Mat> masks;
  for (const cv::Mat& image : images) masks.push_back(gv::key::key(image, key));
  gv::HullOptions hull;
  hull.voxel = 0.001;
  hull.box = Eigen::AlignedBox3d(Eigen::Vector3d(-0.0756, 0.0197, -0.0144), // the README's tight box
                                Eigen::Vector3d(0.0309, 0.1839, 0.0647));  // grown by 2 mm
  const gv::Mesh mesh = mesh_of(gv::visual_hull(capture.rig().cameras, masks, hull));

  const Judged j = judge(capture, mesh, images, masks, {0, 5, 10});
  std::printf("temple, cameras 0, 5, 10 left out: IoU %.4f, PSNR %.2f dB (one flat colour: %.2f dB)\n", j.iou,
              j.psnr, j.flat_psnr);
  EXPECT_GE(j.iou, 0.80);
  EXPECT_GE(j.psnr, 16.5);
  EXPECT_GE(j.psnr, j.flat_psnr + 1); // the plaster is nearly one colour: its texture is worth less
}
