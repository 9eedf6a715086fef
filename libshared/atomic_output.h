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

// An output folder that appears whole or not at all (gv-blend's videos): writers fill temp_path(), a
// folder beside the final one; commit() moves the old folder aside, renames the new one into place and
// removes the old. Without commit() the temporary folder is removed with what is in it.
class AtomicFolder {
public:
  explicit AtomicFolder(std::filesystem::path path);
  ~AtomicFolder();
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& path() const { return path_; }
  void commit();

private:
  std::filesystem::path path_, temp_;
  bool committed_ = false;
};

} // namespace gv
