#pragma once
// An output file that appears whole or not at all: writers fill temp_path(), commit() renames it onto
// the final path. Without commit() (an exception, an early return) the temporary file is removed, so a
// failed step never leaves a target that Make would think fresh.
#include <filesystem>
#include <string>
#include <utility>

namespace gv {

// What a file and a folder written whole share: the final path, the temporary beside it, and its removal
// (with what it holds) unless commit() ran.
class AtomicTarget {
public:
  AtomicTarget(const AtomicTarget&) = delete;
  AtomicTarget& operator=(const AtomicTarget&) = delete;
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& path() const { return path_; }

protected:
  explicit AtomicTarget(std::filesystem::path path) : path_(std::move(path)) {}
  ~AtomicTarget();
  std::filesystem::path path_, temp_;
  bool committed_ = false;
};

// temp_path() is beside the final path and has its extension, so that libraries that choose the format
// by the extension (OpenImageIO, libav) see the right one.
class AtomicOutput : public AtomicTarget {
public:
  explicit AtomicOutput(std::filesystem::path path);
  void commit();
};

// An output folder that appears whole or not at all (gv-blend's videos): writers fill temp_path(), a
// folder beside the final one; commit() moves the old folder aside, renames the new one into place and
// removes the old. Without commit() the temporary folder is removed with what is in it.
class AtomicFolder : public AtomicTarget {
public:
  explicit AtomicFolder(std::filesystem::path path);
  void commit();
};

} // namespace gv
