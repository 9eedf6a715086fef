#include "tests/fuzz/fuzz.h"

#include "libshared/context.h"

#include <unistd.h>

#include <fstream>

namespace gv::fuzz {
namespace {

struct Folder {
  std::filesystem::path path;
  Folder() {
    // One worker thread: a decoder's own threads would make a run depend on timing.
    Context c = context();
    c.threads = 1;
    c.quiet = true;
    set_context(c);
    path = std::filesystem::temp_directory_path() / ("gv-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~Folder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

} // namespace

const std::filesystem::path& folder() {
  static const Folder f;
  return f.path;
}

std::string write(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = folder() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path.string();
}

} // namespace gv::fuzz
