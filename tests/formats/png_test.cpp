#include "formats/png.h"

#include "libshared/error.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("gv-png-test-" + std::to_string(::getpid()) + "-" + name);
}

// A 7×5 image of the given OpenCV type with every pixel different.
cv::Mat pattern(int type) {
  cv::Mat m(5, 7, type);
  cv::randu(m, cv::Scalar::all(0), cv::Scalar::all(CV_MAT_DEPTH(type) == CV_16U ? 65535 : 255));
  return m;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// Our reader and cv::imread agree on every colour type and depth a capture may hold, both ways.
// As cv::imread reads them, but for 16-bit images, whose values are rounded to 8 bits (v·255/65535)
// where imread keeps the high byte.
TEST(Png, ReadsLikeImread) {
  const auto largest_difference = [](const cv::Mat& a, const cv::Mat& b) {
    if (a.size() != b.size() || a.type() != b.type()) return 1e9;
    double m = 0;
    const cv::Mat d = cv::abs(a - b) + cv::abs(b - a);
    cv::minMaxLoc(d.reshape(1), nullptr, &m);
    return m;
  };
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3}) {
    const fs::path path = temp("t" + std::to_string(type) + ".png");
    ASSERT_TRUE(cv::imwrite(path.string(), pattern(type)));
    cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR), grey = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    if (CV_MAT_DEPTH(type) == CV_16U) {
      cv::imread(path.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR).convertTo(bgr, CV_8U, 255.0 / 65535);
      cv::imread(path.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE).convertTo(grey, CV_8U, 255.0 / 65535);
    }
    EXPECT_EQ(largest_difference(gv::read_png(path, gv::PngChannels::bgr), bgr), 0) << "type " << type;
    // libpng's and OpenCV's weights for grey round differently, by one level at most.
    EXPECT_LE(largest_difference(gv::read_png(path, gv::PngChannels::grey), grey), CV_MAT_DEPTH(type) == CV_16U ? 1 : 0)
        << "type " << type;
    fs::remove(path);
  }
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The writer keeps cv::imwrite's bytes (the files gv-synth, gv-key, gv-import and gv-play write), on an
// image with flat runs, gradients and noise, so that filtering and compression both matter.
TEST(Png, WritesTheBytesOfImwriteAndReadsThemBack) {
  for (int type : {CV_8UC1, CV_8UC3}) {
    cv::Mat image(48, 64, type, cv::Scalar::all(0));
    for (int y = 0; y < image.rows; ++y)
      for (int x = 0; x < image.cols; ++x)
        for (int k = 0; k < image.channels(); ++k)
          image.ptr<unsigned char>(y)[x * image.channels() + k] =
              static_cast<unsigned char>(y < 16 ? 40 * k : y < 32 ? 4 * x + 3 * k : (x * 37 + y * 91 + k * 13) % 251);
    const fs::path ours = temp("ours.png"), theirs = temp("theirs.png");
    ASSERT_TRUE(gv::write_png(ours, image));
    ASSERT_TRUE(cv::imwrite(theirs.string(), image));
    EXPECT_EQ(bytes_of(ours), bytes_of(theirs)) << "type " << type;
    EXPECT_TRUE(same(gv::read_png(ours, type == CV_8UC1 ? gv::PngChannels::grey : gv::PngChannels::bgr), image));
    fs::remove(ours);
    fs::remove(theirs);
  }
  EXPECT_FALSE(gv::write_png(temp("deep.png"), pattern(CV_16UC1)));
  EXPECT_FALSE(gv::write_png(temp("no-such-folder") / "x.png", pattern(CV_8UC1)));
  EXPECT_FALSE(fs::exists(temp("deep.png")));
}

void expect_error(const fs::path& path, const std::string& reason) {
  try {
    gv::read_png(path, gv::PngChannels::grey);
    ADD_FAILURE() << path << " was read";
  } catch (const gv::Error& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(Png, RefusesBadFiles) {
  expect_error(temp("missing.png"), "cannot open");
  const fs::path path = temp("bad.png");
  std::ofstream(path).close();
  expect_error(path, "empty file");
  std::ofstream(path) << "not a picture";
  expect_error(path, "not a PNG file");
  ASSERT_TRUE(cv::imwrite(path.string(), pattern(CV_8UC3)));
  {
    // One byte of the image data flipped: the chunk's CRC no longer matches.
    std::fstream damaged(path, std::ios::in | std::ios::out | std::ios::binary);
    const auto middle = static_cast<std::streamoff>(fs::file_size(path) / 2);
    damaged.seekg(middle);
    const char byte = static_cast<char>(damaged.get() ^ 0x5a);
    damaged.seekp(middle);
    damaged.put(byte);
  }
  expect_error(path, "corrupt or truncated PNG");
  ASSERT_TRUE(cv::imwrite(path.string(), pattern(CV_8UC3)));
  fs::resize_file(path, fs::file_size(path) - 20);
  expect_error(path, "truncated PNG (no IEND chunk)");
  fs::remove(path);
}

} // namespace

// The size from the header alone, as gv-import takes a camera's from its first image.
TEST(Png, SizeFromTheHeader) {
  const fs::path path = temp("size.png");
  ASSERT_TRUE(gv::write_png(path, cv::Mat(7, 13, CV_8UC1, cv::Scalar(9))));
  const std::optional<cv::Size> size = gv::png_size(path);
  ASSERT_TRUE(size);
  EXPECT_EQ(*size, cv::Size(13, 7));
  std::ofstream(path) << "not a picture, though long enough for a header";
  EXPECT_FALSE(gv::png_size(path));
  EXPECT_FALSE(gv::png_size(temp("missing.png")));
  fs::remove(path);
}
