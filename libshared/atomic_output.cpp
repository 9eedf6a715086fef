#include "libshared/atomic_output.h"

#include "libshared/error.h"

#include <system_error>
#include <unistd.h>

namespace gv {

AtomicOutput::AtomicOutput(std::filesystem::path path) : path_(std::move(path)) {
  if (path_.empty()) throw Error("", "empty output path");
  auto dir = path_.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw Error(path_.string(), "folder " + dir.string() + " does not exist");
  if (std::filesystem::is_directory(path_)) throw Error(path_.string(), "is a folder");
  temp_ = dir / ("." + path_.stem().string() + ".tmp" + std::to_string(::getpid()) +
                 path_.extension().string());
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  if (!std::filesystem::exists(temp_, ec)) throw Error(path_.string(), "nothing was written");
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw Error(path_.string(), "cannot write: " + ec.message());
  committed_ = true;
}

} // namespace gv
