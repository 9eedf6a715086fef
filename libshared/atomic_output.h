#pragma once
// An output file that appears whole or not at all: writers fill temp_path(), commit() renames it onto
// the final path. Without commit() (an exception, an early return) the temporary file is removed, so a
// failed step never leaves a target that Make would think fresh.
#include <filesystem>
#include <string>

namespace gv {

class AtomicOutput {
public:
  explicit AtomicOutput(std::filesystem::path path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  // Beside the final path and with its extension, so that libraries that choose the format by the
  // extension (OpenImageIO, libav) see the right one.
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& path() const { return path_; }
  void commit();

private:
  std::filesystem::path path_, temp_;
  bool committed_ = false;
};

} // namespace gv
