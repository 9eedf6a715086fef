#pragma once
// The conventions every gv tool shares, in one place: the common options (-h/--help, --version, -q, -v,
// --threads, --stats), one-line errors "gv-x: FILE: reason", exit codes 0 / 1 / 2 (CLI11's own codes are
// mapped to 2), and the --stats JSON written atomically when the tool is done. Cli::run puts the common
// options into the Context (libshared/context.h) that library code reads.
//
//   int main(int argc, char** argv) {
//     gv::Cli cli("gv-info", "describe gv files");
//     Options o;
//     cli.app().add_option("FILE", o.files, "...")->required();
//     return cli.run(argc, argv, [&] { return describe(o); });
//   }
#include "libshared/context.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace gv {

struct CommonOptions {
  bool quiet = false;   // -q: no warnings, no progress
  int verbose = 0;      // -v: notes on stderr, more with -vv
  unsigned threads = 0; // --threads: 0 = one per core
  std::string stats;    // --stats FILE: timings and quality figures as JSON
};

class Cli {
public:
  Cli(std::string name, std::string description);
  CLI::App& app() { return app_; }
  const CommonOptions& common() const { return common_; }

  // Parses argv and runs body, whose return value is the exit status. gv::Error and other exceptions
  // become one line on stderr and status 1, gv::UsageError and parse errors status 2.
  int run(int argc, char** argv, const std::function<int()>& body);

private:
  CLI::App app_;
  CommonOptions common_;
};

// Option checks with plain messages ("--voxel: must be positive"), for CLI11's ->check().
extern const CLI::Validator positive;     // > 0
extern const CLI::Validator non_negative; // >= 0

} // namespace gv
