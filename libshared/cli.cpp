#include "libshared/cli.h"

#include "libshared/error.h"
#include "libshared/stats.h"

#include <csignal>
#include <iostream>

#ifndef GV_VERSION
#define GV_VERSION "0.0.0"
#endif

namespace gv {
namespace {

void print_error(const std::string& message) { std::cerr << tool_name() << ": " << message << "\n"; }

} // namespace

const CLI::Validator positive(
    [](std::string& text) {
      double v = 0;
      return CLI::detail::lexical_cast(text, v) && v > 0 ? std::string() : std::string("must be positive");
    },
    "POSITIVE");
const CLI::Validator non_negative(
    [](std::string& text) {
      double v = 0;
      return CLI::detail::lexical_cast(text, v) && v >= 0 ? std::string() : std::string("must not be negative");
    },
    "NON-NEGATIVE");

Cli::Cli(std::string name, std::string description) : app_(std::move(description), name) {
  Context c = context();
  c.tool = name;
  set_context(std::move(c));
  app_.set_version_flag("--version", name + " " GV_VERSION);
  app_.add_flag("-q,--quiet", common_.quiet, "No warnings and no progress on stderr");
  app_.add_flag("-v,--verbose", common_.verbose, "Notes on stderr (-vv for more)");
  app_.add_option("--threads", common_.threads, "Worker threads (0: one per core)")
      ->capture_default_str();
  app_.add_option("--stats", common_.stats, "Write timings and quality figures as JSON to FILE");
}

int Cli::run(int argc, char** argv, const std::function<int()>& body) {
  // A file-size limit (ulimit -f) then fails a write with EFBIG, which the writer reports in one line and
  // cleans up after, instead of killing the process with a partial temporary file left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  Context c = context();
  // What made a file, without the options that cannot change what is written (threads, verbosity, the
  // stats file), so that a file's bytes are the same whatever they were.
  c.provenance = c.tool + " " GV_VERSION;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" || a == "--stats") {
      ++i;
      continue;
    }
    if (a.rfind("--threads=", 0) == 0 || a.rfind("--stats=", 0) == 0 || a == "-v" || a == "--verbose" || a == "-q" ||
        a == "--quiet")
      continue;
    c.provenance += " " + a;
  }
  set_context(c);
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app_.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << tool_name() << " " GV_VERSION << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    print_error(std::string(e.what()) + " (see " + tool_name() + " --help)");
    return 2;
  }
  c.threads = common_.threads;
  c.verbose = common_.verbose;
  c.quiet = common_.quiet;
  set_context(std::move(c));
  try {
    Timer total("total");
    int status = body();
    total.stop();
    if (!common_.stats.empty()) write_stats(common_.stats);
    return status;
  } catch (const UsageError& e) {
    print_error(e.what());
    return 2;
  } catch (const Error& e) {
    print_error(e.what());
  } catch (const std::exception& e) {
    print_error(e.what());
  }
  return 1;
}

} // namespace gv
