// gv-diff A B: compares two meshes, geometry images or geometry videos and grades the difference.
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "tools/gv-diff/diff.h"

#include <cmath>
#include <iostream>

namespace {

struct Options {
  std::string a, b;
  bool json = false;
  gv::DiffOptions diff;
};

// One --fail-X/--warn-X pair: CLI11 fills a double, and only a given option becomes a threshold.
struct LimitArgs {
  double fail = 0, warn = 0;
  CLI::Option *fail_option = nullptr, *warn_option = nullptr;

  // `worse` is "beyond" for distances, "below" for PSNRs.
  void add(CLI::App& app, const std::string& suffix, const std::string& worse, const std::string& what) {
    fail_option = app.add_option("--fail" + suffix, fail, "Fail (exit 4) " + worse + " this " + what);
    warn_option = app.add_option("--warn" + suffix, warn, "Warn (exit 3) " + worse + " this " + what);
  }
  gv::Limit limit(bool psnr) const {
    gv::Limit l;
    for (auto [option, value] : {std::pair{fail_option, fail}, std::pair{warn_option, warn}}) {
      if (option->count() == 0) continue;
      if (!std::isfinite(value) || (!psnr && value < 0))
        throw gv::UsageError(option->get_name() + " " + option->as<std::string>() +
                             (psnr ? ": not a number of dB" : ": not a distance ≥ 0"));
      (option == fail_option ? l.fail : l.warn) = value;
    }
    return l;
  }
};

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-diff", "Compare two meshes (.ply .obj .off), geometry images (.exr) or geometry videos (.avi).\n"
                         "Exit status: 0 same within --warn, 1 unreadable file, 2 usage, 3 warning (beyond --warn),\n"
                         "4 failure (beyond --fail), 5 not comparable (different kinds, sizes or frame counts).\n"
                         "Without any threshold, a difference beyond 1e-6 fails.");
  Options o;
  auto& app = cli.app();
  app.add_option("A", o.a, "The reference file")->required();
  app.add_option("B", o.b, "The file compared with it")->required();
  LimitArgs distance, rms, psnr, position, normal, colour;
  distance.add(app, "", "beyond", "distance: Hausdorff (m) for meshes, largest difference of any channel for images");
  rms.add(app, "-rms", "beyond", "RMS surface distance (m); the RMS of P for images");
  psnr.add(app, "-psnr", "below", "PSNR (dB) of the positions, and of the colours of videos");
  position.add(app, "-P", "beyond", "largest difference of the P channels (instead of --fail/--warn)");
  normal.add(app, "-N", "beyond", "largest difference of the N channels (instead of --fail/--warn)");
  colour.add(app, "-RGB", "beyond", "largest difference of the R G B channels (instead of --fail/--warn)");
  app.add_option("--samples", o.diff.samples,
                 "Points sampled on each mesh's faces besides its vertices (default: one per face)")
      ->check(CLI::Range(0L, 1000000000L));
  app.add_flag("--json", o.json, "Print the figures as JSON");

  return cli.run(argc, argv, [&] {
    o.diff.distance = distance.limit(false);
    o.diff.rms = rms.limit(false);
    o.diff.psnr = psnr.limit(true);
    o.diff.position = position.limit(false);
    o.diff.normal = normal.limit(false);
    o.diff.colour = colour.limit(false);
    gv::DiffResult result = gv::diff_files(o.a, o.b, o.diff);
    for (const auto& [key, value] : result.figures.items()) gv::stats()[key] = value;
    if (!cli.common().quiet) gv::print_result(result, std::cout, o.json, cli.common().verbose > 0);
    return static_cast<int>(result.grade);
  });
}
