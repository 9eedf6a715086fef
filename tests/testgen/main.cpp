// gv-testgen KIND ARGS... — writes small test inputs (analytic surfaces, rigs, broken files) for the
// golden cases and unit tests, so that the tests carry no binary blobs. Not installed.
#include "tests/testgen/testgen.h"

#include "libshared/error.h"

#include <iostream>

int main(int argc, char** argv) {
  auto& kinds = gv::testgen::registry();
  if (argc < 2 || !kinds.count(argv[1])) {
    std::cerr << "usage: gv-testgen KIND ARGS...\nkinds:";
    for (auto& [name, kind] : kinds) std::cerr << "\n  " << name << " " << kind.usage;
    std::cerr << "\n";
    return 2;
  }
  try {
    return kinds.at(argv[1]).run(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "gv-testgen: " << e.what() << "\n";
    return 1;
  }
}
