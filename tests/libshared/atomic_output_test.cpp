#include "libshared/atomic_output.h"

#include "libshared/error.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("gv-atomic-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

} // namespace

TEST(AtomicOutput, CommitMovesTheWholeFileIntoPlace) {
  auto dir = scratch("commit");
  {
    gv::AtomicOutput out(dir / "mesh.ply");
    EXPECT_EQ(out.temp_path().extension(), ".ply");
    std::ofstream(out.temp_path()) << "data";
    EXPECT_FALSE(fs::exists(dir / "mesh.ply"));
    out.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "mesh.ply"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicOutput, WithoutCommitNothingIsLeft) {
  auto dir = scratch("abandon");
  {
    gv::AtomicOutput out(dir / "frame.exr");
    std::ofstream(out.temp_path()) << "half";
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicOutput, MissingFolderIsAnError) {
  EXPECT_THROW(gv::AtomicOutput(scratch("missing") / "no" / "such.ply"), gv::Error);
}

TEST(AtomicOutput, OutputsWrittenAtOnceNeverShareATemporary) {
  auto dir = scratch("shared");
  gv::AtomicOutput a(dir / "0001.ply"), b(dir / "0001.ply"), c(dir / "0001.sphere.ply");
  EXPECT_NE(a.temp_path(), b.temp_path());
  EXPECT_NE(a.temp_path(), c.temp_path());
}

// What a killed writer left (its process gone) is removed by the next writer of the output; what a
// running one is writing is not.
TEST(AtomicOutput, TemporariesOfKilledWritersAreRemoved) {
  auto dir = scratch("stale");
  fs::path live;
  {
    gv::AtomicOutput running(dir / "hull.vdb");
    live = running.temp_path();
    std::ofstream(live) << "being written";
    std::string name = live.filename().string();
    // The same host, a process id that cannot be running (above the kernel's pid_max).
    const std::string own = std::to_string(::getpid()) + "-";
    std::string dead = name.replace(name.find(own), own.size(), "99999999-");
    std::ofstream(dir / dead) << "half";
    std::ofstream(dir / ".hull.tmp-otherhost-1-0.vdb") << "another host's";
    gv::AtomicOutput next(dir / "hull.vdb");
    EXPECT_FALSE(fs::exists(dir / dead));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(dir / ".hull.tmp-otherhost-1-0.vdb"));
  }
  EXPECT_FALSE(fs::exists(live));
}
