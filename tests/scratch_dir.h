#pragma once
// A folder of its own for a test: the tests of one binary run at once under ctest -j, and the same test
// runs at once in another build folder or under --repeat, so no two may share a name. TMPDIR/gv-NAME-XXXXXX.
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace gv::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("gv-" + name + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a folder like " + pattern);
  return pattern;
}

// A scratch_dir that is removed with everything in it when the scope ends.
struct ScratchFolder {
  std::filesystem::path dir;
  explicit ScratchFolder(const std::string& name) : dir(scratch_dir(name)) {}
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
};

} // namespace gv::test
