#include "formats/volume.h"

#include "libshared/error.h"
#include "libshared/read_text.h"
#include "tests/scratch_dir.h"

#include <openvdb/io/File.h>

#include <gtest/gtest.h>

#include <bitset>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {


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


// The grid, block and end offsets in the table of contents of a file gv wrote: they follow the
// descriptor's name, type and (empty) parent, which as one run of bytes appear nowhere else.
struct GridOffsets {
  std::size_t at; // where the three offsets are stored
  std::int64_t grid, block, end;
};
GridOffsets grid_offsets(const std::string& bytes, const std::string& name, const std::string& type) {
  auto sized = [](const std::string& text) {
    const auto n = static_cast<std::uint32_t>(text.size());
    return std::string(reinterpret_cast<const char*>(&n), 4) + text;
  };
  const std::string descriptor = sized(name) + sized(type) + sized("");
  GridOffsets o{bytes.find(descriptor), 0, 0, 0};
  EXPECT_NE(o.at, std::string::npos);
  if (o.at == std::string::npos) return o;
  o.at += descriptor.size();
  std::memcpy(&o.grid, bytes.data() + o.at, 8);
  std::memcpy(&o.block, bytes.data() + o.at + 8, 8);
  std::memcpy(&o.end, bytes.data() + o.at + 16, 8);
  return o;
}

void put_int64(std::string& bytes, std::size_t at, std::int64_t value) {
  bytes.replace(at, 8, reinterpret_cast<const char*>(&value), 8);
}

} // namespace

TEST(Volume, RoundTripAndStableBytes) {
  gv::test::ScratchFolder dir("volume-test");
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
  EXPECT_EQ(gv::read_text(dir / "a.vdb"), gv::read_text(dir / "b.vdb"));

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
  gv::test::ScratchFolder dir("volume-test");
  EXPECT_EQ(error_of(dir / "missing.vdb"), "no such file");
  write_bytes(dir / "empty.vdb", "");
  EXPECT_EQ(error_of(dir / "empty.vdb"), "empty file");
  write_bytes(dir / "mesh.vdb", "ply\nformat ascii 1.0\n");
  EXPECT_EQ(error_of(dir / "mesh.vdb"), "not an OpenVDB file (it is a PLY file)");

  gv::write_volume(ball(), dir / "a.vdb");
  std::string bytes = gv::read_text(dir / "a.vdb");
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

// The counts in a grid's tree, which OpenVDB allocates by before it reads what they count, are checked
// against the grid's extent first; each file here is refused in one line, by read_volume and by
// summarize_volume alike.
TEST(Volume, HostileTrees) {
  gv::test::ScratchFolder dir("volume-test");
  gv::write_volume(ball(), dir / "a.vdb");
  const std::string bytes = gv::read_text(dir / "a.vdb");
  const GridOffsets occupancy = grid_offsets(bytes, "occupancy", "Tree_float_5_4_3");
  ASSERT_NE(occupancy.at, std::string::npos);
  // The first leaf's buffer: its value mask (64 bytes), the kind of its inactive values (all background
  // in the ball: none saved), then the length of its blosc chunk.
  const auto leaf = static_cast<std::size_t>(occupancy.block);
  ASSERT_EQ(bytes[leaf + 64], 0);
  const std::size_t chunk = leaf + 65;
  std::int64_t length = 0;
  std::memcpy(&length, bytes.data() + chunk, 8);
  ASSERT_GT(length, 0);
  std::size_t active = 0;
  for (std::size_t i = 0; i < 64; ++i) active += std::bitset<8>(static_cast<unsigned char>(bytes[leaf + i])).count();
  ASSERT_GT(active, 1u);

  auto refusal = [&](const std::string& name, const std::string& hostile) {
    write_bytes(dir / name, hostile);
    const std::string reason = error_of(dir / name);
    EXPECT_EQ(error_of(dir / name, gv::VolumeGrids::occupancy), reason);
    try {
      gv::summarize_volume(dir / name);
      ADD_FAILURE() << name << " summarized";
    } catch (const gv::Error& e) {
      EXPECT_EQ(e.reason(), reason);
    }
    return reason;
  };

  std::string huge = bytes; // the fuzz finding: a chunk of 140 TB
  put_int64(huge, chunk, std::int64_t(1) << 47);
  EXPECT_EQ(refusal("huge.vdb", huge), "damaged: a compressed chunk of 140737488355328 bytes runs past the grid's end");

  std::string short_raw = bytes; // read by OpenVDB 10 into the leaf's buffer before the sizes are compared
  put_int64(short_raw, chunk, -1);
  EXPECT_EQ(refusal("short-raw.vdb", short_raw),
            "damaged: an uncompressed chunk of 1 byte where " + std::to_string(4 * active) + " are expected");
  std::string long_raw = bytes;
  put_int64(long_raw, chunk, -(std::int64_t(1) << 40));
  EXPECT_EQ(refusal("long-raw.vdb", long_raw), "damaged: an uncompressed chunk of 1099511627776 bytes where " +
                                                   std::to_string(4 * active) + " are expected");

  // The colour grid is the last: its buffers cut short by one byte, its end offset with them, so that
  // the table of contents agrees with the file's size.
  const GridOffsets colour = grid_offsets(bytes, "colour", "Tree_vec3s_5_4_3");
  ASSERT_EQ(static_cast<std::size_t>(colour.end), bytes.size());
  std::string cut = bytes.substr(0, bytes.size() - 1);
  put_int64(cut, colour.at + 16, colour.end - 1);
  const std::string reason = refusal("cut-buffer.vdb", cut);
  EXPECT_EQ(reason.rfind("damaged: a compressed chunk of ", 0), 0u) << reason;
  EXPECT_NE(reason.find(" bytes runs past the grid's end"), std::string::npos) << reason;

  // The block offset moved one byte into the topology: the topology then runs past it.
  std::string early_block = bytes;
  put_int64(early_block, occupancy.at + 8, occupancy.block - 1);
  EXPECT_EQ(refusal("early-block.vdb", early_block), "damaged: a grid's topology runs past its buffers");

  // A delayed-load record of 2^31 leaves: OpenVDB would allocate 18 GB for its two arrays.
  std::string many_leaves = bytes;
  const std::size_t record = many_leaves.find("__delayedload");
  ASSERT_NE(record, std::string::npos);
  many_leaves.replace(record + 17, 4, std::string("\0\0\0\x80", 4));
  EXPECT_EQ(refusal("many-leaves.vdb", many_leaves), "damaged: a delayed-load record of more leaves than the grid can hold");

  // An instance shares another grid's tree (OpenVDB writes one for a shallow copy).
  auto shared = openvdb::FloatGrid::create();
  shared->setName("occupancy");
  auto copy = shared->copyGrid();
  copy->setName("copy");
  openvdb::io::File(dir / "instance.vdb").write({shared, copy});
  EXPECT_EQ(refusal("instance.vdb", gv::read_text(dir / "instance.vdb")),
            "grid \"copy\" is an instance of grid \"occupancy\", which gv does not read");

  // Grid types the walk does not know are refused by name.
  std::string other_type = bytes;
  other_type.replace(occupancy.at - 4 - 16 + 5, 5, "int32");
  EXPECT_EQ(refusal("other-type.vdb", other_type),
            "grid \"occupancy\" is of type \"Tree_int32_5_4_3\"; gv reads FloatGrid (Tree_float_5_4_3) and "
            "Vec3SGrid (Tree_vec3s_5_4_3) grids");
}

// Volumes of many leaves: OpenVDB's delayed-load record in a grid's metadata (a leaf count and two
// compressed arrays of that many) is then far smaller than its count, and must not be taken for damage;
// a record of 48 to 127 leaves holds its mask array padded to 128 bytes.
TEST(Volume, ManyLeaves) {
  gv::test::ScratchFolder dir("volume-test");
  for (int side : {4, 13}) {
    const auto leaves = static_cast<std::uint32_t>(side * side * side);
    gv::Volume volume;
    volume.occupancy = openvdb::FloatGrid::create(0.0f);
    volume.occupancy->setTransform(gv::volume_transform(0.01, Eigen::Vector3d::Zero()));
    auto occupancy = volume.occupancy->getAccessor();
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k) occupancy.setValue(openvdb::Coord(8 * i, 8 * j, 8 * k), 1.0f);
    ASSERT_EQ(volume.occupancy->tree().leafCount(), leaves);
    gv::write_volume(volume, dir / "leaves.vdb");
    const std::string bytes = gv::read_text(dir / "leaves.vdb");
    const std::size_t record = bytes.find("__delayedload");
    ASSERT_NE(record, std::string::npos);
    std::uint32_t size = 0, count = 0, mask_chunk = 0, mask_bytes = 0;
    std::memcpy(&size, bytes.data() + record + 13, 4);
    std::memcpy(&count, bytes.data() + record + 17, 4);
    std::memcpy(&mask_chunk, bytes.data() + record + 21, 4);
    std::memcpy(&mask_bytes, bytes.data() + record + 29, 4); // the blosc header's uncompressed size
    EXPECT_EQ(count, leaves);
    if (side == 4) {
      EXPECT_EQ(mask_bytes, 128u);
    } else {
      EXPECT_LT(size, count);
    }
    EXPECT_GT(mask_chunk, 0u);
    EXPECT_EQ(gv::read_volume(dir / "leaves.vdb").occupancy->activeVoxelCount(), leaves) << side;
  }
}

TEST(Volume, WriteIsAtomic) {
  gv::test::ScratchFolder dir("volume-test");
  EXPECT_THROW(gv::write_volume(ball(), dir / "no/such/dir/a.vdb"), std::exception);
  EXPECT_TRUE(fs::is_empty(dir.dir));
}
