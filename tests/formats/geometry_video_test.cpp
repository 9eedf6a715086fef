#include "formats/geometry_video.h"
#include "tests/scratch_dir.h"

#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

class GeometryVideoFile : public ::testing::Test {
protected:
  void SetUp() override {
    dir = gv::test::scratch_dir("gvid-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string at(const std::string& name) const { return (dir / name).string(); }
  fs::path dir;
};

// A moving ellipsoid whose mirrored border pixels differ by a little noise, as a resampler's would, and
// whose colours are exact 8-bit values.
gv::GeometryImage frame(int N, int t) {
  gv::GeometryImage g;
  g.size = N;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      Eigen::Vector3d d = gv::octahedral_direction(r, c, N);
      float wobble = 1e-6f * static_cast<float>((r * 7 + c * 13) % 5);
      g.position.push_back(Eigen::Vector3f(0.3f * d.x() + 0.05f * t + wobble, 0.2f * d.y(), 0.9f * d.z() + 1.0f));
      g.colour.push_back(Eigen::Vector3f((r * 3 + t) % 256, (c * 5) % 256, (r + c) % 256) / 255.0f);
    }
  return g;
}

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  void add(const gv::GeometryImage& g) {
    for (const auto& p : g.position) {
      lo = lo.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
    }
  }
};

gv::GeometryVideoHeader encode(const std::string& path, int N, int frames, bool paper) {
  Box box;
  for (int t = 0; t < frames; ++t) box.add(frame(N, t));
  auto header = gv::geometry_video_quantisation(box.lo, box.hi, paper, path);
  header.size = N;
  header.level = frame(N, 0).level();
  header.frames = frames;
  gv::GeometryVideoWriter writer(path, header);
  for (int t = 0; t < frames; ++t) writer.add(frame(N, t), "frame" + std::to_string(t));
  writer.finish();
  return header;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void check_round_trip(const std::string& path, int N, int frames, bool paper) {
  auto written = encode(path, N, frames, paper);
  gv::GeometryVideoReader reader(path);
  const auto& h = reader.header();
  EXPECT_EQ(h.size, N);
  EXPECT_EQ(h.frames, frames);
  EXPECT_EQ(h.bits, paper ? 8 : 16);
  EXPECT_EQ(h.origin, written.origin);
  EXPECT_EQ(h.step, written.step);
  gv::GeometryImage g;
  int t = 0, last = N - 1;
  while (reader.read(g)) {
    auto original = frame(N, t);
    ASSERT_EQ(g.size, N);
    ASSERT_EQ(g.normal.size(), g.position.size());
    for (int i = 0; i < N * N; ++i) {
      // The writer gives every pixel identified with another the value of the pair's lower index.
      int from = std::min(i, gv::octahedral_mirror(i, N));
      if (from == last || from == last * N) from = 0;
      for (int k = 0; k < 3; ++k)
        EXPECT_LE(std::abs(g.position[i][k] - original.position[from][k]), 0.5 * h.step[k] * (1 + 1e-4) + 1e-6)
            << "frame " << t << " pixel " << i << " axis " << k;
      EXPECT_EQ(g.colour[i], original.colour[from]) << "frame " << t << " pixel " << i;
      EXPECT_NEAR(g.normal[i].norm(), 1, 1e-5);
      int m = gv::octahedral_mirror(i, N);
      EXPECT_EQ(g.position[i], g.position[m]);
      EXPECT_EQ(g.normal[i], g.normal[m]);
    }
    for (int corner : {last, last * N, last * N + last}) EXPECT_EQ(g.position[corner], g.position[0]);
    ++t;
  }
  EXPECT_EQ(t, frames);
  EXPECT_FALSE(reader.read(g));
}

TEST_F(GeometryVideoFile, RoundTrip16Bit) { check_round_trip(at("clip.avi"), 33, 4, false); }
TEST_F(GeometryVideoFile, RoundTripPaper) { check_round_trip(at("clip.avi"), 17, 3, true); }

TEST_F(GeometryVideoFile, StepsAndHeader) {
  auto h = gv::geometry_video_quantisation({0, 0, 0}, {0.6, 0.4, 1.8}, false, "x");
  EXPECT_DOUBLE_EQ(h.step.z(), 1.8 / 65535);
  auto p = gv::geometry_video_quantisation({0, 0, 0}, {0.6, 0.4, 1.8}, true, "x");
  EXPECT_EQ(p.step, Eigen::Vector3d::Constant(0.01));
  EXPECT_THROW(gv::geometry_video_quantisation({0, 0, 0}, {0.6, 0.4, 2.6}, true, "x"), gv::Error);
  auto flat = gv::geometry_video_quantisation({0, 0, 1}, {1, 1, 1}, false, "x");
  EXPECT_GT(flat.step.z(), 0);

  encode(at("clip.avi"), 17, 2, false);
  auto header = gv::read_geometry_video_header(at("clip.avi"));
  EXPECT_EQ(header.size, 17);
  EXPECT_EQ(header.level, 4);
  EXPECT_EQ(header.frames, 2);
  EXPECT_EQ(header.fps, 25);
  EXPECT_TRUE(header.colour);
  EXPECT_NE(read_bytes(at("clip.avi")).find("\"gv\":\"geometry-video\""), std::string::npos);
}

TEST_F(GeometryVideoFile, ByteStable) {
  encode(at("a.avi"), 17, 2, false);
  encode(at("b.avi"), 17, 2, false);
  EXPECT_EQ(read_bytes(at("a.avi")), read_bytes(at("b.avi")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2); // no temp left
}

TEST_F(GeometryVideoFile, EncodeRefusesMismatches) {
  auto h = gv::geometry_video_quantisation({-1, -1, 0}, {1, 1, 2}, false, "x");
  h.size = 17;
  h.frames = 2;
  {
    gv::GeometryVideoWriter writer(at("sizes.avi"), h);
    writer.add(frame(17, 0), "a.exr");
    try {
      writer.add(frame(33, 1), "b.exr");
      ADD_FAILURE() << "a frame of another size was taken";
    } catch (const gv::Error& e) {
      EXPECT_EQ(e.file(), "b.exr");
    }
  }
  {
    gv::GeometryVideoWriter writer(at("short.avi"), h);
    writer.add(frame(17, 0), "a.exr");
    EXPECT_THROW(writer.finish(), gv::Error);
  }
  {
    auto small = gv::geometry_video_quantisation({0, 0, 0}, {0.1, 0.1, 0.1}, false, "x");
    small.size = 17;
    small.frames = 1;
    gv::GeometryVideoWriter writer(at("box.avi"), small);
    EXPECT_THROW(writer.add(frame(17, 0), "a.exr"), gv::Error);
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

std::string error_of(const std::string& path) {
  try {
    gv::GeometryVideoReader reader(path);
    gv::GeometryImage g;
    while (reader.read(g)) {
    }
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
  ADD_FAILURE() << path << " was read without an error";
  return "";
}

TEST_F(GeometryVideoFile, BadFiles) {
  EXPECT_EQ(error_of(at("missing.avi")), "no such file");
  write_bytes(at("empty.avi"), "");
  EXPECT_EQ(error_of(at("empty.avi")), "empty file");
  write_bytes(at("text.avi"), "this is no video\n");
  EXPECT_EQ(error_of(at("text.avi")).rfind("not a readable AVI file", 0), 0u);

  encode(at("clip.avi"), 33, 3, false);
  std::string bytes = read_bytes(at("clip.avi"));
  // libavformat allocates what a chunk's size says: a size past the end of the file is refused first.
  std::string long_list = bytes;
  ASSERT_EQ(long_list.find("LIST"), 12u);
  long_list.replace(16, 4, "\xff\xff\xff\x7f");
  write_bytes(at("long-list.avi"), long_list);
  EXPECT_EQ(error_of(at("long-list.avi")), "not a readable AVI file (a chunk at byte 12 runs past the end of what holds it)");
  write_bytes(at("header-only.avi"), bytes.substr(0, 200));
  EXPECT_NE(error_of(at("header-only.avi")), "");
  write_bytes(at("half.avi"), bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(error_of(at("half.avi")), "");
  write_bytes(at("cut.avi"), bytes.substr(0, bytes.size() * 9 / 10));
  EXPECT_NE(error_of(at("cut.avi")), "");

  std::string foreign = bytes;
  foreign.replace(foreign.find("geometry-video"), 14, "something-else");
  write_bytes(at("foreign.avi"), foreign);
  EXPECT_EQ(error_of(at("foreign.avi")).rfind("not a gv geometry video", 0), 0u);
  std::string broken = bytes;
  broken[broken.find("\"step\"") + 8] = 'x';
  write_bytes(at("broken-json.avi"), broken);
  EXPECT_EQ(error_of(at("broken-json.avi")).rfind("not a gv geometry video", 0), 0u);

  // Damage inside the coded frames (between the AVI's "movi" and its index): the slices' CRCs catch it.
  std::size_t movi = bytes.find("movi"), index = bytes.rfind("idx1");
  ASSERT_LT(movi, index);
  for (double where : {0.2, 0.5, 0.8}) {
    std::string damaged = bytes;
    std::size_t at_byte = movi + static_cast<std::size_t>(where * (index - movi));
    for (std::size_t k = 0; k < 16; ++k) damaged[at_byte + k] = static_cast<char>(damaged[at_byte + k] ^ 0x5a);
    write_bytes(at("damaged.avi"), damaged);
    EXPECT_NE(error_of(at("damaged.avi")), "") << where;
  }
}

// A damaged video decoded beside sound ones, on other threads: only the damaged one fails. (The CRC
// failures come through libav's log, which is one for the whole process.)
TEST_F(GeometryVideoFile, DamageIsBlamedOnItsOwnVideoWhenOthersDecodeAtTheSameTime) {
  encode(at("sound.avi"), 65, 12, false);
  std::string bytes = read_bytes(at("sound.avi"));
  std::size_t movi = bytes.find("movi"), index = bytes.rfind("idx1");
  for (std::size_t k = 0; k < 24; ++k) bytes[movi + (index - movi) / 3 + k] ^= 0x5a;
  write_bytes(at("damaged.avi"), bytes);
  for (int round = 0; round < 20; ++round) {
    std::vector<std::string> errors(8);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < errors.size(); ++i)
      threads.emplace_back([&, i] {
        std::string path = at(i == 0 ? "damaged.avi" : "sound.avi");
        try {
          gv::GeometryVideoReader reader(path);
          gv::GeometryImage g;
          while (reader.read(g)) {
          }
        } catch (const gv::Error& e) {
          errors[i] = e.what();
        }
      });
    for (auto& t : threads) t.join();
    EXPECT_NE(errors[0], "") << "round " << round;
    for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_EQ(errors[i], "") << "round " << round;
  }
}

} // namespace
