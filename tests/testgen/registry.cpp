#include "tests/testgen/testgen.h"

namespace gv::testgen {

std::map<std::string, Kind>& registry() {
  static std::map<std::string, Kind> kinds;
  return kinds;
}

} // namespace gv::testgen
