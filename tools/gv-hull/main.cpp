// gv-hull: the visual hull of one frame of a capture, as an OpenVDB occupancy volume.
#include "formats/capture.h"
#include "formats/voxel_volume.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "libshared/visual_hull.h"

#include <sstream>

namespace {

struct Options {
  std::string capture, motion, output;
  int frame = -1;
  double voxel = 0.01;
  std::vector<double> box;
  int min_views = 0;
  int subsamples = 2;
  std::string outside = "reject";
};

// The rig's world unit in metres: --voxel is in metres whatever the data set's unit.
double metres_per_unit(const gv::Rig& rig, const std::string& file) {
  if (rig.units == "m") return 1;
  if (rig.units == "dm") return 0.1;
  if (rig.units == "cm") return 0.01;
  if (rig.units == "mm") return 0.001;
  throw gv::Error(file, "unknown units '" + rig.units + "'");
}

int run(const Options& o) {
  gv::Capture capture(o.capture);
  const gv::Rig& rig = capture.rig();
  gv::HullOptions options;
  options.voxel = o.voxel / metres_per_unit(rig, (capture.dir() / "cameras.yaml").string());
  options.min_views = o.min_views;
  options.subsamples = o.subsamples;
  options.outside_rejects = o.outside == "reject";
  if (!o.box.empty()) {
    if (o.box.size() != 6) throw gv::UsageError("--box takes 6 numbers: XMIN YMIN ZMIN XMAX YMAX ZMAX");
    options.box = Eigen::AlignedBox3d(Eigen::Vector3d(o.box[0], o.box[1], o.box[2]),
                                      Eigen::Vector3d(o.box[3], o.box[4], o.box[5]));
    if (options.box.isEmpty()) throw gv::UsageError("--box: each minimum must be below its maximum");
  }
  std::vector<cv::Mat> masks;
  {
    gv::Timer timer("read");
    masks = capture.masks(o.motion, o.frame);
  }
  gv::VoxelGrid hull;
  {
    gv::Timer timer("hull");
    try {
      hull = gv::visual_hull(rig.cameras, masks, options);
    } catch (const gv::Error& e) {
      if (!e.file().empty()) throw;
      throw gv::Error(capture.mask_path(o.motion, 0, o.frame).parent_path().parent_path().string(), e.reason());
    }
  }
  gv::stats()["voxels"] = hull.value.size();
  gv::stats()["occupied"] = hull.occupied();
  gv::note("hull: " + std::to_string(hull.occupied()) + " voxels of " + std::to_string(hull.value.size()));
  gv::Timer timer("write");
  gv::write_volume(gv::volume_from_grid(hull), o.output);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-hull", "The visual hull of one frame of a capture, carved coarse to fine from its masks.");
  Options o;
  auto& app = cli.app();
  app.add_option("CAPTURE", o.capture, "Capture folder (cameras.yaml, masks)")->required();
  app.add_option("--motion", o.motion, "Motion to read")->required();
  app.add_option("--frame", o.frame, "Frame number")->required()->check(gv::non_negative);
  app.add_option("-o,--output", o.output, "Output volume (.vdb)")->required();
  app.add_option("--voxel", o.voxel, "Voxel edge length in metres")->capture_default_str()->check(gv::positive);
  app.add_option("--box", o.box, "Carving box XMIN YMIN ZMIN XMAX YMAX ZMAX in world units (default: from the silhouette cones)")
      ->expected(6);
  app.add_option("--min-views", o.min_views, "Keep a voxel that at most N-K cameras reject (default: all N)")
      ->check(gv::non_negative);
  app.add_option("--subsamples", o.subsamples, "Samples per axis in a surface voxel, for a fractional occupancy")
      ->capture_default_str()->check(CLI::Range(1, 8));
  app.add_option("--outside", o.outside, "What a camera says of a point outside its image: reject or ignore")
      ->capture_default_str()->check(CLI::IsMember({"reject", "ignore"}));
  return cli.run(argc, argv, [&] { return run(o); });
}
