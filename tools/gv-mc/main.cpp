// gv-mc: the surface of a volume as a closed, smoothed mesh (the paper's §3.1).
#include "formats/capture.h"
#include "formats/mesh.h"
#include "formats/voxel_volume.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/mesh_topology.h"
#include "libshared/stats.h"
#include "tools/gv-mc/genus_zero.h"
#include "tools/gv-mc/surface.h"
#include "tools/gv-mc/vertex_colour.h"

#include <optional>

namespace {

struct Options {
  std::string volume, output, capture, motion;
  int frame = -1;
  float iso = 0.5f;
  bool keep_topology = false;
  gv::SurfaceOptions surface;
};

int run(const Options& o) {
  if (!o.capture.empty() && (o.motion.empty() || o.frame < 0))
    throw gv::UsageError("--capture needs --motion and --frame");
  std::optional<gv::Capture> capture;
  if (!o.capture.empty()) capture.emplace(o.capture); // a bad capture fails before any work
  gv::VoxelGrid grid;
  {
    gv::Timer timer("read");
    grid = gv::grid_from_volume(gv::read_volume(o.volume, gv::VolumeGrids::occupancy));
  }
  auto& s = gv::stats();
  if (!o.keep_topology) {
    gv::Timer timer("genus0");
    const gv::GenusZeroReport repair = gv::make_genus_zero(grid, o.iso);
    if (repair.removed > 0 || repair.added > 0)
      gv::note("genus 0: " + std::to_string(repair.removed) + " voxels cut from handles, " +
               std::to_string(repair.added) + " filled in cavities");
    s["genus0_removed_voxels"] = repair.removed;
    s["genus0_added_voxels"] = repair.added;
  }
  gv::Mesh mesh;
  gv::SurfaceReport report;
  {
    gv::Timer timer("mesh");
    gv::TriangleSoup soup = gv::marching_cubes(grid, o.iso);
    try {
      mesh = gv::make_surface(soup, o.surface, &report);
    } catch (const gv::Error& e) {
      throw gv::Error(o.volume, e.reason());
    }
  }
  if (report.components > 1)
    gv::note(std::to_string(report.components - 1) + " smaller components left out (" +
             std::to_string(report.dropped_faces) + " faces)");
  gv::MeshTopology topology = gv::mesh_topology(mesh);
  if (topology.genus != 0) gv::warn(o.volume + ": the surface has genus " + std::to_string(topology.genus));
  s["vertices"] = topology.vertices;
  s["faces"] = topology.faces;
  s["genus"] = topology.genus;
  s["components_dropped"] = report.components - 1;
  if (capture) {
    gv::Timer timer("colour");
    std::vector<cv::Mat> images = capture->images(o.motion, o.frame);
    try {
      s["vertices_seen"] = gv::colour_vertices(mesh, capture->rig().cameras, images);
    } catch (const gv::Error& e) {
      throw gv::Error(e.file().empty() ? o.capture : e.file(), e.reason());
    }
  }
  gv::Timer timer("write");
  gv::write_mesh(mesh, o.output, capture.has_value());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-mc", "The surface of an occupancy volume by marching cubes, smoothed, as a closed PLY mesh.");
  Options o;
  auto& app = cli.app();
  app.add_option("VOLUME", o.volume, "Input volume (.vdb with an occupancy grid)")->required();
  app.add_option("-o,--output", o.output, "Output mesh (.ply)")->required();
  app.add_option("--iso", o.iso, "Iso value of the occupancy")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--smooth", o.surface.smoothing, "Taubin smoothing iterations")->capture_default_str()
      ->check(gv::non_negative);
  app.add_option("--lambda", o.surface.lambda, "Taubin shrink factor")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--mu", o.surface.mu, "Taubin inflate factor (negative, |mu| > lambda)")->capture_default_str()
      ->check(CLI::Range(-1.0, 0.0));
  app.add_option("--capture", o.capture, "Colour the vertices from this capture tree's cameras");
  app.add_option("--motion", o.motion, "With --capture, the motion");
  app.add_option("--frame", o.frame, "With --capture, the frame")->check(CLI::Range(0, 1000000));
  app.add_flag("--keep-topology", o.keep_topology,
               "Mesh the volume as it is, handles and cavities included (no genus-0 repair)");
  return cli.run(argc, argv, [&] { return run(o); });
}
