#include "libshared/atomic_output.h"

#include "libshared/error.h"

#include <gtest/gtest.h>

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
