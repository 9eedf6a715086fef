#include "libshared/atomic_output.h"

#include "libshared/error.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <system_error>

namespace gv {
namespace {

// "HOST-PID-N": no two outputs being written share a temporary name, whether in one process (threads),
// in processes that make -j runs at once, or on the hosts of a cluster that share a folder.
std::string writer_id() {
  static std::atomic<unsigned> next{0};
  char host[256] = "host";
  ::gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(::getpid()) + "-" + std::to_string(next++);
}

// A process killed while writing (SIGKILL, a power cut) leaves its temporary file (or folder) behind,
// never the output. The next writer of the same output removes those of this host's processes that no longer run.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& prefix, const std::string& suffix) {
  char host[256] = "host";
  ::gethostname(host, sizeof host - 1);
  const std::string own = prefix + host + "-";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(own) || !name.ends_with(suffix)) continue;
    const std::string rest = name.substr(own.size());
    const long pid = std::strtol(rest.c_str(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      std::filesystem::remove_all(entry.path(), ec);
  }
}

// The temporary beside `path` for one writer, ".STEM.tmp-HOST-PID-N" + suffix, once `path`'s folder is
// known to exist and the stale temporaries of killed writers are gone.
std::filesystem::path temporary_beside(const std::filesystem::path& path, const std::string& stem, const std::string& suffix) {
  const auto dir = path.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw Error(path.string(), "folder " + dir.string() + " does not exist");
  const std::string prefix = "." + stem + ".tmp-";
  remove_stale_temporaries(dir, prefix, suffix);
  return dir / (prefix + writer_id() + suffix);
}

} // namespace

AtomicTarget::~AtomicTarget() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove_all(temp_, ec);
  }
}

AtomicOutput::AtomicOutput(std::filesystem::path path) : AtomicTarget(std::move(path)) {
  if (path_.empty()) throw Error("", "empty output path");
  temp_ = temporary_beside(path_, path_.stem().string(), path_.extension().string());
  if (std::filesystem::is_directory(path_)) throw Error(path_.string(), "is a folder");
}

void AtomicOutput::commit() {
  std::error_code ec;
  if (!std::filesystem::exists(temp_, ec)) throw Error(path_.string(), "nothing was written");
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw Error(path_.string(), "cannot write: " + ec.message());
  committed_ = true;
}

AtomicFolder::AtomicFolder(std::filesystem::path path) : AtomicTarget(std::move(path)) {
  if (path_.empty() || path_.filename().empty()) throw Error(path_.string(), "not a folder name");
  temp_ = temporary_beside(path_, path_.filename().string(), "");
  std::error_code ec;
  if (std::filesystem::exists(path_, ec) && !std::filesystem::is_directory(path_, ec))
    throw Error(path_.string(), "is a file, not a folder");
  if (!std::filesystem::create_directory(temp_, ec)) throw Error(path_.string(), "cannot create: " + ec.message());
}

void AtomicFolder::commit() {
  std::error_code ec;
  const auto old = path_.parent_path() / ("." + path_.filename().string() + ".tmp-" + writer_id());
  if (std::filesystem::exists(path_, ec)) {
    std::filesystem::rename(path_, old, ec);
    if (ec) throw Error(path_.string(), "cannot replace: " + ec.message());
  }
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw Error(path_.string(), "cannot write: " + ec.message());
  committed_ = true;
  std::filesystem::remove_all(old, ec);
}

} // namespace gv
