// The reconstruction's accuracy floor: a visual hull at 1 cm from the true masks of a default gv-synth
// capture (10 cameras, 720×576), meshed by Marching Cubes and smoothed, lies within the 8 mm mean
// of the true surface both ways. The 95th-percentile floors sit above the figures scripts/bench-reconstruction
// measures (about 15 mm from the truth to the mesh, where silhouettes cannot see into the concavities),
// so that a regression, not the noise of one frame, fails them.
#include "formats/capture.h"
#include "formats/mesh.h"
#include "libshared/mesh_arrays.h"
#include "libshared/point_mesh_distance.h"
#include "libshared/visual_hull.h"
#include "tools/gv-mc/marching_cubes.h"
#include "tools/gv-mc/surface.h"
#include "tools/gv-photohull/photo_hull.h"
#include "tools/gv-synth/synth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Figures {
  double mean_mm = 0, p95_mm = 0;
};

// From the vertices of `from` (about evenly spaced on both meshes: 1 cm voxels, a 1.5 cm skin grid) to
// the surface `to`.
Figures distances(const gv::MeshArrays& from, const gv::MeshArrays& to) {
  std::vector<double> d;
  for (const auto& c : gv::PointMeshDistance(to.V, to.F).closest(from.V)) d.push_back(1000 * std::sqrt(c.squared_distance));
  std::sort(d.begin(), d.end());
  return {std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size()),
          d[static_cast<std::size_t>(0.95 * static_cast<double>(d.size() - 1))]};
}

} // namespace

TEST(Reconstruction, HullOfTrueMasksWithinEightMillimetres) {
  const fs::path dir = fs::temp_directory_path() / ("gv-reconstruction-test-" + std::to_string(::getpid()));
  gv::synth::SynthOptions synth;
  synth.output = (dir / "cap").string();
  synth.frames = 1;
  synth.motions = {"walk"};
  gv::synth::synthesize(synth);

  // The true masks sit under truth/walk/mask/, which the capture reads as the masks of motion "truth/walk".
  const gv::Capture capture(dir / "cap");
  const std::vector<cv::Mat> masks = capture.masks("truth/walk", 0);
  const gv::VoxelGrid hull = gv::visual_hull(capture.rig().cameras, masks, gv::HullOptions{});
  const gv::MeshArrays mesh = gv::mesh_arrays(gv::make_surface(gv::marching_cubes(hull, 0.5f), gv::SurfaceOptions{}));
  const gv::MeshArrays truth = gv::mesh_arrays(gv::read_mesh((dir / "cap/truth/walk/0000.ply").string()));
  fs::remove_all(dir);

  const Figures out = distances(mesh, truth), back = distances(truth, mesh);
  RecordProperty("mesh_to_truth_mean_mm", std::to_string(out.mean_mm));
  RecordProperty("truth_to_mesh_mean_mm", std::to_string(back.mean_mm));
  EXPECT_LE(out.mean_mm, 8.0);
  EXPECT_LE(back.mean_mm, 8.0);
  EXPECT_LE(out.p95_mm, 25.0);
  EXPECT_LE(back.p95_mm, 25.0);
}

// The photo hull where the visual hull is worst: an idle frame, whose arms hang close to the body and leave
// phantoms in front of and behind the torso that no silhouette removes. The colours carve most of them
// (scripts/bench-reconstruction, which samples the meshes evenly by area, measures 13.3 mm from the hull's
// mesh to the true surface and 7.8 mm from the photo hull's; from the vertices, as here, the figures are
// higher), and the carving never eats into the true surface: the truth lies no farther from the photo
// hull's mesh than from the hull's.
TEST(Reconstruction, PhotoHullCarvesTheIdlePhantomsAndNotTheBody) {
  const fs::path dir = fs::temp_directory_path() / ("gv-reconstruction-photo-test-" + std::to_string(::getpid()));
  gv::synth::SynthOptions synth;
  synth.output = (dir / "cap").string();
  synth.frames = 1;
  synth.motions = {"idle"};
  gv::synth::synthesize(synth);

  const gv::Capture capture(dir / "cap");
  const auto& cameras = capture.rig().cameras;
  const std::vector<cv::Mat> images = capture.images("idle", 0), masks = capture.masks("truth/idle", 0);
  const gv::VoxelGrid hull = gv::visual_hull(capture.rig().cameras, masks, gv::HullOptions{});
  const gv::PhotoHull photo = gv::photo_hull(cameras, images, masks, hull, gv::PhotoHullOptions{});
  auto mesh_of = [](const gv::VoxelGrid& grid) {
    return gv::mesh_arrays(gv::make_surface(gv::marching_cubes(grid, 0.5f), gv::SurfaceOptions{}));
  };
  const gv::MeshArrays hull_mesh = mesh_of(hull), photo_mesh = mesh_of(photo.grid);
  const gv::MeshArrays truth = gv::mesh_arrays(gv::read_mesh((dir / "cap/truth/idle/0000.ply").string()));
  fs::remove_all(dir);

  EXPECT_TRUE(photo.converged);
  const Figures out = distances(photo_mesh, truth), back = distances(truth, photo_mesh);
  const Figures hull_out = distances(hull_mesh, truth), hull_back = distances(truth, hull_mesh);
  RecordProperty("hull_mesh_to_truth_mean_mm", std::to_string(hull_out.mean_mm));
  RecordProperty("photo_mesh_to_truth_mean_mm", std::to_string(out.mean_mm));
  RecordProperty("hull_truth_to_mesh_mean_mm", std::to_string(hull_back.mean_mm));
  RecordProperty("photo_truth_to_mesh_mean_mm", std::to_string(back.mean_mm));
  EXPECT_LE(out.mean_mm, 10.0);
  EXPECT_LT(out.mean_mm, 0.75 * hull_out.mean_mm);
  EXPECT_LE(back.mean_mm, hull_back.mean_mm);
  EXPECT_LE(back.p95_mm, hull_back.p95_mm);
}
