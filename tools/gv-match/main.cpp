// gv-match SOURCE.exr TARGET.exr -o MATCHED.exr: SOURCE's surface resampled at TARGET's pixels by
// spherical matching (the paper's §4), so that the two images can be blended pixel by pixel.
#include "formats/geometry_image.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "libshared/geometry_image_match.h"

#include <optional>

namespace {

struct Options {
  std::string source, target, output, init;
  gv::match::MatchOptions match;
};

int run(const Options& o) {
  gv::Timer read_timer("read");
  const gv::GeometryImage source = gv::read_geometry_image(o.source), target = gv::read_geometry_image(o.target);
  std::optional<gv::GeometryImage> init;
  if (!o.init.empty()) init = gv::read_geometry_image(o.init);
  read_timer.stop();
  gv::match::MatchReport report;
  const gv::match::NamedImage init_named{init ? *init : source, o.init};
  gv::GeometryImage matched = gv::match::match_images({source, o.source}, {target, o.target}, o.match, report,
                                                      init ? &init_named : nullptr);
  auto& s = gv::stats();
  s["rotation_free_energy"] = report.rotation_free_energy;
  s["yaw_degrees"] = report.yaw * 180 / M_PI;
  s["energy"] = report.energy;
  s["flips"] = report.flips;
  for (const auto& l : report.levels)
    s["levels"].push_back({{"level", l.level}, {"vertices", l.vertices}, {"iterations", l.iterations},
                           {"max_move", l.max_move}, {"flips", l.flips}, {"seconds", l.seconds}});
  gv::Timer timer("write");
  gv::write_geometry_image(matched, o.output);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-match", "Match two geometry images on the sphere (Starck et al. Sec. 4): SOURCE resampled at "
                          "TARGET's pixels, with the correspondence itself.");
  Options o;
  auto& app = cli.app();
  auto& m = o.match;
  app.add_option("SOURCE", o.source, "The geometry image to resample (EXR)")->required();
  app.add_option("TARGET", o.target, "The geometry image whose pixels it is resampled at (EXR)")->required();
  app.add_option("-o,--output", o.output, "The matched source (EXR)")->required();
  app.add_option("--lambda", m.lambda, "λ: weight of the regulariser against the data (Eq. 4)")
      ->capture_default_str()->check(CLI::Range(0.0, 0.999));
  app.add_option("--sigma-x", m.sigma_x, "σx: expected position disparity, world units (Eq. 5)")
      ->capture_default_str()->check(gv::positive);
  app.add_option("--sigma-n", m.sigma_n, "σn: expected normal disparity (Eq. 5)")->capture_default_str()->check(gv::positive);
  app.add_option("--sigma-c", m.sigma_c, "σc: expected colour disparity on 0..255 (Eq. 5)")
      ->capture_default_str()->check(gv::positive);
  app.add_option("--epsilon", m.epsilon, "ε: a level ends when no vertex moves further on the unit sphere")
      ->capture_default_str()->check(gv::positive);
  app.add_option("--max-iterations", m.max_iterations, "Iterations per level at most")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  app.add_option("--levels", m.levels, "Match on the finest K levels of the subdivision only (0: all; 1 with --init)")
      ->capture_default_str()->check(CLI::Range(0, 12));
  app.add_option("--yaw-search", m.yaw_search,
                 "Try the source turned about the vertical (z) by 360°·k/K, k < K, and keep the lowest free energy")
      ->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--init", o.init, "Start from this earlier match onto the same TARGET (its correspondence)");
  app.add_flag("--keep-centroids", m.keep_centroids,
               "Compare world positions as they are instead of about each surface's centroid");
  return cli.run(argc, argv, [&] { return run(o); });
}
