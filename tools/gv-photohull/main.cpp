// gv-photohull: the photo hull of one frame — the visual hull carved where the cameras' colours disagree.
#include "formats/capture.h"
#include "formats/voxel_volume.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "tools/gv-photohull/photo_hull.h"

namespace {

struct Options {
  std::string capture, motion, hull, output;
  int frame = -1;
  gv::PhotoHullOptions photo;
};

int run(const Options& o) {
  gv::Capture capture(o.capture);
  const gv::Rig& rig = capture.rig();
  gv::VoxelGrid hull;
  std::vector<cv::Mat> images, masks;
  {
    gv::Timer timer("read");
    hull = gv::grid_from_volume(gv::read_volume(o.hull, gv::VolumeGrids::occupancy));
    masks = capture.masks(o.motion, o.frame);
    images = capture.images(o.motion, o.frame);
  }
  gv::PhotoHull photo;
  {
    gv::Timer timer("photohull");
    try {
      photo = gv::photo_hull(rig.cameras, images, masks, hull, o.photo);
    } catch (const gv::Error& e) {
      if (!e.file().empty()) throw;
      throw gv::Error(o.hull, e.reason());
    }
  }
  gv::stats()["iterations"] = photo.iterations;
  gv::stats()["threshold"] = photo.threshold;
  const long hull_voxels = hull.occupied();
  gv::stats()["hull_voxels"] = hull_voxels;
  gv::stats()["carved"] = photo.carved;
  gv::stats()["occupied"] = photo.grid.occupied();
  gv::stats()["surface"] = photo.surface;
  gv::stats()["unseen"] = photo.unseen;
  gv::note("photo hull: " + std::to_string(photo.carved) + " of " + std::to_string(hull_voxels) +
           " voxels carved in " + std::to_string(photo.iterations) + " passes at a threshold of " +
           std::to_string(photo.threshold));
  if (!photo.converged)
    gv::warn("stopped after " + std::to_string(photo.iterations) + " passes with voxels still inconsistent");
  gv::Timer timer("write");
  gv::write_volume(gv::volume_from_grid(photo.grid, &photo.colour), o.output);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-photohull",
              "The photo hull of one frame: its visual hull carved by Generalized Voxel Coloring.");
  Options o;
  auto& app = cli.app();
  app.add_option("CAPTURE", o.capture, "Capture folder (cameras.yaml, images, masks)")->required();
  app.add_option("HULL", o.hull, "Visual hull of the frame (.vdb, from gv-hull)")->required();
  app.add_option("--motion", o.motion, "Motion to read")->required();
  app.add_option("--frame", o.frame, "Frame number")->required()->check(gv::non_negative);
  app.add_option("-o,--output", o.output, "Output volume (.vdb) with occupancy and colour")->required();
  app.add_option("--threshold", o.photo.threshold,
                 "Carve a voxel whose cameras' mean colours have a standard deviation above this, in 8-bit levels")
      ->capture_default_str()->check(gv::non_negative);
  app.add_option("--adaptive", o.photo.adaptive,
                 "Raise the threshold by this many times the pixels' standard deviation within each view")
      ->capture_default_str()->check(gv::non_negative);
  app.add_option("--relative", o.photo.relative,
                 "Raise the threshold to at least this many times the median standard deviation on the visual "
                 "hull's surface (0: off)")
      ->capture_default_str()->check(gv::non_negative);
  app.add_option("--min-views", o.photo.min_views, "Never carve a voxel seen by fewer cameras")
      ->capture_default_str()->check(gv::positive);
  app.add_option("--iterations", o.photo.max_iterations, "Carving passes at most")
      ->capture_default_str()->check(gv::positive);
  return cli.run(argc, argv, [&] { return run(o); });
}
