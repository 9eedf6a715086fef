#include "libshared/context.h"

#include <iostream>

#ifndef GV_VERSION
#define GV_VERSION "0.0.0"
#endif

namespace gv {
namespace {

Context& current() {
  static Context c;
  return c;
}

} // namespace

std::string default_provenance() { return "gv " GV_VERSION; }

const Context& context() { return current(); }
void set_context(Context c) { current() = std::move(c); }

void warn(const std::string& message) {
  if (!context().quiet) std::cerr << context().tool << ": warning: " << message << "\n";
}

void note(const std::string& message, int level) {
  if (context().verbose >= level) std::cerr << context().tool << ": " << message << "\n";
}

} // namespace gv
