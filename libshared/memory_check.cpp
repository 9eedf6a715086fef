#include "libshared/memory_check.h"

#include "libshared/error.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace gv {

double physical_memory() {
  double bytes = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  // A container's limit (cgroup v2), when it has one: "max" otherwise.
  std::ifstream limit("/sys/fs/cgroup/memory.max");
  double cgroup = 0;
  if (limit >> cgroup && cgroup > 0) bytes = std::min(bytes, cgroup);
  return bytes;
}

void check_memory(double bytes, const std::string& what, const std::string& hint) {
  const double available = physical_memory();
  if (bytes <= available) return;
  char text[160];
  std::snprintf(text, sizeof text, " needs about %.3g GB of memory, this machine has %.3g GB: ", bytes / 1e9,
                available / 1e9);
  throw UsageError(what + text + hint);
}

} // namespace gv
