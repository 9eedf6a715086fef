#include "formats/geometry_image.h"
#include "tests/scratch_dir.h"

#include "libshared/error.h"
#include "libshared/octahedral.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

namespace fs = std::filesystem;

namespace {

class GeometryImageFile : public ::testing::Test {
protected:
  void SetUp() override {
    dir = gv::test::scratch_dir("gim-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string at(const std::string& name) const { return (dir / name).string(); }
  fs::path dir;
};

gv::GeometryImage ellipsoid(int N) {
  gv::GeometryImage g;
  g.size = N;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      Eigen::Vector3d d = gv::octahedral_direction(r, c, N);
      g.position.push_back(Eigen::Vector3f(0.3f * d.x(), 0.2f * d.y(), 0.9f * d.z() + 1.0f));
      g.normal.push_back(d.cast<float>());
      g.colour.push_back(Eigen::Vector3f(float(r) / (N - 1), float(c) / (N - 1), 0.5f));
    }
  return g;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Writes a w×h float EXR with the given channel names, every sample `value`, bypassing gv's writer.
void write_raw(const std::string& path, int w, int h, const std::vector<std::string>& names, float value) {
  Imf::Header header(w, h);
  Imf::FrameBuffer frame;
  std::vector<float> pixels(static_cast<std::size_t>(w) * h, value);
  for (const auto& name : names) {
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    frame.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data()), sizeof(float),
                                  sizeof(float) * w));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(h);
}

std::string error_of(const std::string& path) {
  try {
    gv::read_geometry_image(path);
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), path);
    return e.reason();
  }
  ADD_FAILURE() << path << " was read without an error";
  return "";
}

TEST_F(GeometryImageFile, RoundTrip) {
  auto g = ellipsoid(17);
  gv::write_geometry_image(g, at("a.exr"));
  auto back = gv::read_geometry_image(at("a.exr"));
  EXPECT_EQ(back.size, 17);
  EXPECT_EQ(back.level(), 4);
  EXPECT_EQ(back.units, "m");
  ASSERT_EQ(back.position.size(), g.position.size());
  ASSERT_EQ(back.normal.size(), g.normal.size());
  ASSERT_EQ(back.colour.size(), g.colour.size());
  for (std::size_t i = 0; i < g.position.size(); ++i) {
    EXPECT_EQ(back.position[i], g.position[i]); // float32: exact
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(back.normal[i][k], float(Imath::half(g.normal[i][k])));
      EXPECT_EQ(back.colour[i][k], float(Imath::half(g.colour[i][k])));
    }
  }
}

TEST_F(GeometryImageFile, HeaderAndChannelFormats) {
  gv::write_geometry_image(ellipsoid(33), at("a.exr"));
  Imf::InputFile in(at("a.exr").c_str());
  const Imf::Header& header = in.header();
  EXPECT_EQ(header.typedAttribute<Imf::IntAttribute>("gv:size").value(), 33);
  EXPECT_EQ(header.typedAttribute<Imf::IntAttribute>("gv:level").value(), 5);
  EXPECT_EQ(header.typedAttribute<Imf::StringAttribute>("gv:units").value(), "m");
  EXPECT_EQ(header.typedAttribute<Imf::StringAttribute>("gv:layout").value(), "octahedral");
  EXPECT_FALSE(header.typedAttribute<Imf::StringAttribute>("Software").value().empty());
  EXPECT_EQ(header.compression(), Imf::ZIP_COMPRESSION);
  int channels = 0;
  for (auto c = header.channels().begin(); c != header.channels().end(); ++c, ++channels) {
    bool position = std::string(c.name()).rfind("P.", 0) == 0;
    EXPECT_EQ(c.channel().type, position ? Imf::FLOAT : Imf::HALF) << c.name();
  }
  EXPECT_EQ(channels, 9);
}

TEST_F(GeometryImageFile, ByteStable) {
  auto g = ellipsoid(17);
  gv::write_geometry_image(g, at("a.exr"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1100)); // a timestamp would differ now
  gv::write_geometry_image(g, at("b.exr"));
  EXPECT_EQ(read_bytes(at("a.exr")), read_bytes(at("b.exr")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2); // no temp left
}

TEST_F(GeometryImageFile, PositionsOnly) {
  auto g = ellipsoid(5);
  g.normal.clear();
  g.colour.clear();
  gv::write_geometry_image(g, at("a.exr"));
  auto back = gv::read_geometry_image(at("a.exr"));
  EXPECT_TRUE(back.normal.empty());
  EXPECT_TRUE(back.colour.empty());
  EXPECT_EQ(back.position, g.position);
}

// Material coordinates, a correspondence and a match's header travel through the file unchanged: float32
// channels under their own names, string attributes under "gv:".
TEST_F(GeometryImageFile, FurtherChannelsAndAttributes) {
  auto g = ellipsoid(9);
  for (const char* name : {"M.X", "M.Y", "M.Z", "S.X"}) {
    auto& values = g.channels[name];
    for (std::size_t i = 0; i < g.position.size(); ++i) values.push_back(std::nextafter(0.1f * float(i), 1e9f) + name[2]);
  }
  g.attributes["match:rotation"] = "1 0 0 0 1 0 0 0 1";
  g.attributes["match:energy"] = "12.5";
  gv::write_geometry_image(g, at("a.exr"));
  auto back = gv::read_geometry_image(at("a.exr"));
  EXPECT_EQ(back.channels, g.channels);
  EXPECT_EQ(back.attributes, g.attributes);
  EXPECT_EQ(back.position, g.position);
  gv::write_geometry_image(back, at("b.exr"));
  EXPECT_EQ(read_bytes(at("a.exr")), read_bytes(at("b.exr")));

  g.channels["M.X"].pop_back();
  EXPECT_THROW(gv::write_geometry_image(g, at("c.exr")), gv::Error);
  g.channels.erase("M.X");
  g.channels["P.X"] = g.channels["M.Y"];
  EXPECT_THROW(gv::write_geometry_image(g, at("c.exr")), gv::Error);
  g.channels.erase("P.X");
  g.attributes["layout"] = "flat";
  EXPECT_THROW(gv::write_geometry_image(g, at("c.exr")), gv::Error);
  EXPECT_FALSE(fs::exists(at("c.exr")));
}

TEST_F(GeometryImageFile, OtherSpellings) {
  write_raw(at("lower.exr"), 5, 5, {"P.x", "P.y", "P.z"}, 1.5f);
  write_raw(at("bare.exr"), 5, 5, {"Px", "Py", "Pz", "Nx", "Ny", "Nz"}, 2.5f);
  auto lower = gv::read_geometry_image(at("lower.exr"));
  EXPECT_EQ(lower.position[7], Eigen::Vector3f(1.5f, 1.5f, 1.5f));
  auto bare = gv::read_geometry_image(at("bare.exr"));
  EXPECT_EQ(bare.position[7], Eigen::Vector3f(2.5f, 2.5f, 2.5f));
  EXPECT_EQ(bare.normal.size(), 25u);
}

// Sizes in the header that OpenEXR would trust and allocate are checked before it opens the file.
TEST_F(GeometryImageFile, HostileHeadersAreRefusedBeforeOpenExrSeesThem) {
  gv::write_geometry_image(ellipsoid(5), at("small.exr"));
  const std::string bytes = read_bytes(at("small.exr"));
  auto patched = [&](const char* name, std::size_t at_byte, const std::string& with) {
    std::string b = bytes;
    b.replace(at_byte, with.size(), with);
    std::ofstream(at(name), std::ios::binary) << b;
    return at(name);
  };
  const std::size_t window = bytes.find(std::string("dataWindow\0box2i\0", 17)) + 17 + 4;
  const std::int32_t huge[4] = {0, 0, 16382, 16382};
  const std::string reason = error_of(patched("huge.exr", window, std::string(reinterpret_cast<const char*>(huge), 16)));
  EXPECT_NE(reason.find("16383×16383 pixels would take"), std::string::npos) << reason;
  EXPECT_NE(reason.find("damaged"), std::string::npos) << reason;
  EXPECT_NE(error_of(patched("tiled.exr", 5, "\x02")).find("tiled"), std::string::npos);
  const std::size_t units = bytes.find(std::string("gv:units\0string\0", 16)) + 16;
  EXPECT_EQ(error_of(patched("long-string.exr", units, "\xff\xff\xff\x7f")), "truncated or damaged OpenEXR header");
}

TEST_F(GeometryImageFile, BadFiles) {
  EXPECT_EQ(error_of(at("missing.exr")), "no such file");
  std::ofstream(at("empty.exr")).close();
  EXPECT_EQ(error_of(at("empty.exr")), "empty file");

  gv::write_geometry_image(ellipsoid(33), at("whole.exr"));
  auto bytes = read_bytes(at("whole.exr"));
  std::ofstream(at("truncated.exr"), std::ios::binary).write(bytes.data(), bytes.size() / 2);
  EXPECT_NE(error_of(at("truncated.exr")), "");
  std::ofstream(at("header-only.exr"), std::ios::binary).write(bytes.data(), 40);
  EXPECT_NE(error_of(at("header-only.exr")), "");

  std::ofstream(at("text.exr")) << "not an image at all\n";
  EXPECT_NE(error_of(at("text.exr")), "");
  std::ofstream(at("image.exr"), std::ios::binary) << "\x89PNG\r\n\x1a\n and the rest of a PNG";
  EXPECT_EQ(error_of(at("image.exr")), "not an OpenEXR file (it is a PNG image)");

  write_raw(at("wide.exr"), 7, 5, {"P.X", "P.Y", "P.Z"}, 0.f);
  EXPECT_EQ(error_of(at("wide.exr")).rfind("not square", 0), 0u);
  write_raw(at("even.exr"), 4, 4, {"P.X", "P.Y", "P.Z"}, 0.f);
  EXPECT_NE(error_of(at("even.exr")).find("odd"), std::string::npos);
  write_raw(at("colour.exr"), 5, 5, {"R", "G", "B"}, 0.f);
  EXPECT_EQ(error_of(at("colour.exr")), "no position channels (P.X P.Y P.Z)");
  write_raw(at("nan.exr"), 5, 5, {"P.X", "P.Y", "P.Z"}, std::nanf(""));
  EXPECT_EQ(error_of(at("nan.exr")), "position at row 0, column 0 is not finite");
  EXPECT_NE(error_of(dir.string()), "");
}

TEST_F(GeometryImageFile, WriterRefusesWhatItCannotWrite) {
  gv::GeometryImage g;
  EXPECT_THROW(gv::write_geometry_image(g, at("zero.exr")), gv::Error);
  auto h = ellipsoid(5);
  h.colour.pop_back();
  EXPECT_THROW(gv::write_geometry_image(h, at("short.exr")), gv::Error);
  EXPECT_THROW(gv::write_geometry_image(ellipsoid(5), at("no-such-folder/a.exr")), gv::Error);
  EXPECT_TRUE(fs::is_empty(dir));
}

} // namespace
