#pragma once
// read_text(path): the whole of a text file (a rig, a calibration), for readers that parse it in memory.
// gv::Error(path, reason) when it is a folder, cannot be opened or cannot be read.
#include <string>

namespace gv {

std::string read_text(const std::string& path);

} // namespace gv
