#include "formats/volume.h"

#include "libshared/error.h"

#include <openvdb/io/File.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("gv-volume-test-" + std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// A ball of radius 12 voxels, with a colour that varies per voxel.
gv::Volume ball() {
  gv::Volume volume;
  auto transform = gv::volume_transform(0.01, Eigen::Vector3d(-0.2, 0.1, 0.005));
  volume.occupancy = openvdb::FloatGrid::create(0.0f);
  volume.occupancy->setTransform(transform);
  volume.colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0, 0, 0));
  volume.colour->setTransform(transform);
  auto occupancy = volume.occupancy->getAccessor();
  auto colour = volume.colour->getAccessor();
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j)
      for (int k = -12; k <= 12; ++k)
        if (i * i + j * j + k * k <= 144) {
          occupancy.setValue(openvdb::Coord(i, j, k), 1.0f);
          colour.setValue(openvdb::Coord(i, j, k), openvdb::Vec3s(i / 12.f, j / 13.f, 1.f / 3));
        }
  return volume;
}

std::string error_of(const std::string& path, gv::VolumeGrids grids = gv::VolumeGrids::all) {
  try {
    gv::read_volume(path, grids);
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
  return "no error";
}

} // namespace

TEST(Volume, RoundTripAndStableBytes) {
  TempDir dir;
  gv::Volume volume = ball();
  gv::write_volume(volume, dir / "a.vdb");
  gv::Volume back = gv::read_volume(dir / "a.vdb");
  ASSERT_TRUE(back.occupancy && back.colour);
  EXPECT_EQ(back.occupancy->activeVoxelCount(), volume.occupancy->activeVoxelCount());
  EXPECT_EQ(back.occupancy->transform(), volume.occupancy->transform());
  EXPECT_NEAR(back.occupancy->voxelSize()[0], 0.01, 1e-15);
  // The voxel centre convention: voxel (0, 0, 0) is centred at the origin given to volume_transform.
  auto centre = back.occupancy->indexToWorld(openvdb::Coord(0, 0, 0));
  EXPECT_NEAR((centre - openvdb::Vec3d(-0.2, 0.1, 0.005)).length(), 0, 1e-15);
  auto a = volume.colour->getConstAccessor();
  for (auto it = back.colour->cbeginValueOn(); it; ++it) EXPECT_EQ(*it, a.getValue(it.getCoord()));
  for (auto it = back.occupancy->cbeginValueOn(); it; ++it) EXPECT_EQ(*it, 1.0f);

  // The occupancy alone: the same grid, no colour read.
  gv::Volume occupancy = gv::read_volume(dir / "a.vdb", gv::VolumeGrids::occupancy);
  ASSERT_TRUE(occupancy.occupancy && !occupancy.colour);
  EXPECT_EQ(occupancy.occupancy->activeVoxelCount(), volume.occupancy->activeVoxelCount());
  EXPECT_EQ(occupancy.occupancy->transform(), volume.occupancy->transform());

  gv::write_volume(back, dir / "b.vdb");
  EXPECT_EQ(bytes_of(dir / "a.vdb"), bytes_of(dir / "b.vdb"));

  auto summary = gv::summarize_volume(dir / "a.vdb");
  ASSERT_EQ(summary.grids.size(), 2u);
  for (auto& grid : summary.grids) {
    EXPECT_EQ(grid.type, grid.name == "colour" ? "Tree_vec3s_5_4_3" : "Tree_float_5_4_3");
    EXPECT_EQ(grid.active_voxels, static_cast<long long>(volume.occupancy->activeVoxelCount()));
    EXPECT_NEAR(grid.world_min.x(), -0.2 - 0.125, 1e-12);
    EXPECT_NEAR(grid.world_max.z(), 0.005 + 0.125, 1e-12);
  }
  EXPECT_EQ(summary.provenance.rfind("gv", 0), 0u);
}

TEST(Volume, BadFiles) {
  TempDir dir;
  EXPECT_EQ(error_of(dir / "missing.vdb"), "no such file");
  write_bytes(dir / "empty.vdb", "");
  EXPECT_EQ(error_of(dir / "empty.vdb"), "empty file");
  write_bytes(dir / "mesh.vdb", "ply\nformat ascii 1.0\n");
  EXPECT_EQ(error_of(dir / "mesh.vdb"), "not an OpenVDB file (it is a PLY file)");

  gv::write_volume(ball(), dir / "a.vdb");
  std::string bytes = bytes_of(dir / "a.vdb");
  for (std::size_t keep : {std::size_t(30), bytes.size() / 3, bytes.size() - 100}) {
    write_bytes(dir / "cut.vdb", bytes.substr(0, keep));
    EXPECT_NE(error_of(dir / "cut.vdb").find("truncated"), std::string::npos) << keep;
    EXPECT_NE(error_of(dir / "cut.vdb", gv::VolumeGrids::occupancy).find("truncated"), std::string::npos) << keep;
  }

  // Numbers that OpenVDB would trust are checked first: a newer layout, a grid metadata name of 2 GB.
  std::string newer = bytes;
  newer[8] = static_cast<char>(225);
  write_bytes(dir / "newer.vdb", newer);
  EXPECT_EQ(error_of(dir / "newer.vdb"), "OpenVDB file version 225, this gv reads versions up to 224");
  std::string long_name = bytes;
  const std::size_t name = long_name.find(std::string("\x0d\0\0\0file_bbox_max", 17));
  ASSERT_NE(name, std::string::npos);
  long_name.replace(name, 4, "\xff\xff\xff\x7f");
  write_bytes(dir / "long-name.vdb", long_name);
  EXPECT_EQ(error_of(dir / "long-name.vdb"), "damaged: a grid's metadata runs past the grid's end");

  auto density = openvdb::FloatGrid::create();
  density->setName("density");
  openvdb::io::File(dir / "density.vdb").write({density});
  EXPECT_EQ(error_of(dir / "density.vdb"), "no FloatGrid named \"occupancy\" (grids: density (Tree_float_5_4_3))");
  EXPECT_EQ(error_of(dir / "density.vdb", gv::VolumeGrids::occupancy),
            "no FloatGrid named \"occupancy\" (grids: density (Tree_float_5_4_3))");

  auto stretched = openvdb::FloatGrid::create();
  stretched->setName("occupancy");
  auto map = std::make_shared<openvdb::math::ScaleMap>(openvdb::Vec3d(0.01, 0.01, 0.02));
  stretched->setTransform(std::make_shared<openvdb::math::Transform>(map));
  openvdb::io::File(dir / "stretched.vdb").write({stretched});
  EXPECT_EQ(error_of(dir / "stretched.vdb"), "grid \"occupancy\" has non-uniform voxels");
}

TEST(Volume, WriteIsAtomic) {
  TempDir dir;
  EXPECT_THROW(gv::write_volume(ball(), dir / "no/such/dir/a.vdb"), std::exception);
  EXPECT_TRUE(fs::is_empty(dir.path));
}
