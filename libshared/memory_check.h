#pragma once
// Work that would need more memory than the machine has is refused before anything is allocated, with
// the estimate, instead of being killed by the kernel half-way (or swapping for an hour).
#include <string>

namespace gv {

// Bytes of physical memory of this machine (sysconf), or of the cgroup's limit when that is lower.
double physical_memory();

// Throws UsageError("WHAT needs about X GB of memory, this machine has Y GB: HINT") when `bytes` exceeds
// the machine's physical memory.
void check_memory(double bytes, const std::string& what, const std::string& hint);

} // namespace gv
