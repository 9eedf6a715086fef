#include "tools/gv-import/import.h"

#include "formats/calibration.h"
#include "formats/png.h"
#include "formats/rig.h"
#include "libshared/error.h"
#include "libshared/read_text.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(GV_SOURCE_DIR) / ".." / "shared" / "data";

gv::Rig import(const fs::path& set, const fs::path& capture) {
  gv::ImportOptions o;
  o.dataset = set;
  o.capture = capture;
  gv::import_dataset(o);
  return gv::read_rig((capture / "cameras.yaml").string());
}

// A calibration states no image size: the camera takes its image's, not the data set's usual 640×480.
TEST(Import, CameraSizeIsItsImages) {
  const gv::test::ScratchFolder scratch("import-test");
  fs::create_directories(scratch.dir / "set" / "images");
  std::ofstream(scratch.dir / "set" / "a_par.txt") << "1\na.png 800 0 160 0 800 120 0 0 1 1 0 0 0 1 0 0 0 1 0 0 1\n";
  ASSERT_TRUE(gv::write_png(scratch.dir / "set" / "images" / "a.png", cv::Mat(240, 320, CV_8UC3, cv::Scalar(0))));
  const gv::Rig rig = import(scratch.dir / "set", scratch.dir / "cap");
  ASSERT_EQ(rig.cameras.size(), 1u);
  EXPECT_EQ(rig.cameras[0].width, 320);
  EXPECT_EQ(rig.cameras[0].height, 240);
}

// The dome's floor: the lowest point of the first frame's visual hull, where the silhouettes are there,
// a few centimetres from the feet that its README gives; the README's feet where they are not.
TEST(ImportData, TsinghuaFloorIsWhereTheHullStands) {
  const fs::path set = data / "tsinghua_dome_wd2";
  if (!fs::exists(set)) GTEST_SKIP() << "needs " << set << " (../shared/data is not here)";
  const gv::Rig readme = gv::read_tsinghua_calib((set / "calibParamsI.txt").string());
  const gv::test::ScratchFolder scratch("import-test");
  const gv::Rig carved = import(set, scratch.dir / "cap");
  // The rig's comment says where the floor came from (read_rig does not read comments back).
  EXPECT_NE(gv::read_text((scratch.dir / "cap" / "cameras.yaml").string()).find("visual hull"), std::string::npos);
  EXPECT_LT(std::abs(carved.floor - readme.floor), 0.5) << carved.floor << " against " << readme.floor;
  EXPECT_EQ(carved.up, readme.up);

  fs::create_directories(scratch.dir / "images-only");
  fs::create_symlink(set / "calibParamsI.txt", scratch.dir / "images-only" / "calibParamsI.txt");
  fs::create_directory_symlink(set / "images", scratch.dir / "images-only" / "images");
  const gv::Rig plain = import(scratch.dir / "images-only", scratch.dir / "cap2");
  EXPECT_EQ(plain.floor, readme.floor);
  EXPECT_NE(gv::read_text((scratch.dir / "cap2" / "cameras.yaml").string()).find("README"), std::string::npos);
}

} // namespace
