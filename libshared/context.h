#pragma once
// The run's settings that library code reads: how many workers, how much to say on stderr, and what
// made an output. Cli::run sets it from the command line; a test sets it with ScopedContext. Nothing
// here knows about the command line, so algorithms and formats include this, never cli.h.
#include <string>

namespace gv {

// "gv VERSION", what made a file when no tool's command line is known (tests, benchmarks).
std::string default_provenance();

struct Context {
  std::string tool = "gv";       // the running tool's name ("gv-info"), for messages
  std::string provenance = default_provenance(); // "gv-info 0.1.0 ARGS...": what made a file
  unsigned threads = 0;          // worker threads, 0 = one per core
  int verbose = 0;               // notes on stderr at this level and below
  bool quiet = false;            // no warnings, no progress
};

const Context& context();
void set_context(Context c);

// Sets the context for a scope (a test, a benchmark's run) and puts the previous one back after it.
class ScopedContext {
public:
  explicit ScopedContext(Context c) : saved_(context()) { set_context(std::move(c)); }
  ~ScopedContext() { set_context(saved_); }
  ScopedContext(const ScopedContext&) = delete;
  ScopedContext& operator=(const ScopedContext&) = delete;

private:
  Context saved_;
};

inline const std::string& tool_name() { return context().tool; }
// No date, no host: outputs stay byte-stable.
inline const std::string& provenance() { return context().provenance; }

// "gv-x: warning: MESSAGE" on stderr unless quiet.
void warn(const std::string& message);
// "gv-x: MESSAGE" on stderr at verbosity `level` (-v is 1, -vv is 2).
void note(const std::string& message, int level = 1);

} // namespace gv
