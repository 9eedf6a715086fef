#include "formats/capture.h"

#include "libshared/error.h"

#include <gtest/gtest.h>
#include <ImfArray.h>
#include <ImfRgbaFile.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

constexpr int width = 32, height = 24;

// A tiny capture: two cameras, motion "walk" with 3 PNG frames and masks per camera.
class TinyCapture : public testing::Test {
protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gv-capture-test-" + std::to_string(::getpid()) + "-" +
                                       testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    gv::Rig rig;
    for (const char* name : {"camA", "camB"}) {
      gv::Camera c;
      c.name = name;
      c.width = width;
      c.height = height;
      c.K << 30, 0, 15.5, 0, 30, 11.5, 0, 0, 1;
      rig.cameras.push_back(c);
    }
    gv::write_rig(rig, (dir / "cameras.yaml").string());
    for (int cam = 0; cam < 2; ++cam) {
      fs::create_directories(dir / "walk" / rig.cameras[cam].name);
      fs::create_directories(dir / "walk" / "mask" / rig.cameras[cam].name);
      for (int f = 0; f < 3; ++f) {
        cv::imwrite((dir / "walk" / rig.cameras[cam].name / (gv::Capture::frame_name(f) + ".png")).string(),
                    frame(cam, f));
        cv::Mat m(height, width, CV_8U);
        for (int y = 0; y < height; ++y)
          for (int x = 0; x < width; ++x) m.at<uchar>(y, x) = uchar(x * 8 + f);
        cv::imwrite((dir / "walk" / "mask" / rig.cameras[cam].name / (gv::Capture::frame_name(f) + ".png")).string(), m);
      }
    }
  }
  void TearDown() override { fs::remove_all(dir); }

  static cv::Mat frame(int cam, int f) {
    cv::Mat image(height, width, CV_8UC3);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x * 7), uchar(y * 9), uchar(cam * 100 + f * 40));
    return image;
  }

  // The call fails with a gv::Error whose file ends with `file` and whose reason holds `reason`.
  template <class Fn>
  void expect_error(Fn fn, const std::string& file, const std::string& reason) {
    testing::internal::CaptureStderr();
    try {
      fn();
      ADD_FAILURE() << "no error: " << reason;
    } catch (const gv::Error& e) {
      EXPECT_TRUE(e.file().ends_with(file)) << e.file();
      EXPECT_NE(e.reason().find(reason), std::string::npos) << e.reason();
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  }

  fs::path dir;
};

TEST_F(TinyCapture, ReadsPngSequences) {
  const gv::Capture capture(dir);
  EXPECT_EQ(capture.rig().cameras.size(), 2u);
  EXPECT_EQ(capture.motions(), std::vector<std::string>{"walk"});
  EXPECT_EQ(capture.frame_count("walk"), 3);
  const cv::Mat image = capture.image("walk", 1, 2);
  ASSERT_EQ(image.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(image, frame(1, 2), cv::NORM_INF), 0);
  const cv::Mat mask = capture.mask("walk", 0, 1);
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(mask.at<uchar>(0, 15), 0);   // 121
  EXPECT_EQ(mask.at<uchar>(0, 16), 255); // 129
  EXPECT_EQ(capture.image_path("walk", 0, 7), dir / "walk" / "camA" / "0007.png");
  EXPECT_EQ(capture.mask_path("walk", 1, 0), dir / "walk" / "mask" / "camB" / "0000.png");
  EXPECT_EQ(gv::Capture::frame_name(7), "0007");
}

TEST_F(TinyCapture, BadFrames) {
  const gv::Capture capture(dir);
  expect_error([&] { capture.image("walk", 0, 3); }, "camA/0003.png", "no such frame");
  expect_error([&] { capture.mask("walk", 1, 9); }, "mask/camB/0009.png", "no such mask");
  expect_error([&] { capture.frame_count("run"); }, "run", "no frames, video or masks of camera camA");
  cv::imwrite((dir / "walk" / "camB" / "0001.png").string(), cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)));
  expect_error([&] { capture.image("walk", 1, 1); }, "camB/0001.png", "image is 10×10, camera camB is 32×24");
  const fs::path png = dir / "walk" / "camA" / "0002.png";
  fs::resize_file(png, fs::file_size(png) / 2);
  expect_error([&] { capture.image("walk", 0, 2); }, "camA/0002.png", "truncated PNG (no IEND chunk)");
  {
    const fs::path flipped = dir / "walk" / "camB" / "0002.png";
    std::fstream f(flipped, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(fs::file_size(flipped) / 2));
    f.put('\x5a');
  }
  expect_error([&] { capture.image("walk", 1, 2); }, "camB/0002.png", "corrupt or truncated PNG");
  std::ofstream(dir / "walk" / "camA" / "0001.png") << "GIF89a not a png";
  expect_error([&] { capture.image("walk", 0, 1); }, "camA/0001.png", "not a PNG file");
  std::ofstream(dir / "walk" / "camA" / "0000.png", std::ios::trunc);
  expect_error([&] { capture.image("walk", 0, 0); }, "camA/0000.png", "empty file");
  fs::remove(dir / "cameras.yaml");
  expect_error([&] { gv::Capture{dir}; }, "cameras.yaml", "cannot open");
  expect_error([&] { gv::Capture{dir / "nowhere"}; }, "nowhere", "not a capture folder");
}

// Studios' other formats, through OpenImageIO: 16-bit TIFF (code values scaled with rounding), JPEG, float OpenEXR holding linear light (sRGB-encoded on reading), grey TIFF, any case of the
// extension; a capture may mix them, frame by frame.
TEST_F(TinyCapture, ReadsTiffJpegAndExrFrames) {
  const fs::path camA = dir / "walk" / "camA", camB = dir / "walk" / "camB";
  const cv::Mat a0 = frame(0, 0), a1 = frame(0, 1), a2 = frame(0, 2), b0 = frame(1, 0);
  cv::Mat wide;
  a0.convertTo(wide, CV_16UC3, 257);
  fs::remove(camA / "0000.png");
  ASSERT_TRUE(cv::imwrite((camA / "0000.tif").string(), wide));
  fs::remove(camA / "0001.png");
  ASSERT_TRUE(cv::imwrite((camA / "0001.JPG").string(), a1, {cv::IMWRITE_JPEG_QUALITY, 100}));
  // Linear light: the sRGB code values decoded, as a float EXR holds them (R, G, B = channels 2, 1, 0).
  Imf::Array2D<Imf::Rgba> linear(height, width);
  const auto decode = [](uchar code) {
    const double v = code / 255.0;
    return half(static_cast<float>(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4)));
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const cv::Vec3b p = a2.at<cv::Vec3b>(y, x);
      linear[y][x] = Imf::Rgba(decode(p[2]), decode(p[1]), decode(p[0]), half(1.0f));
    }
  fs::remove(camA / "0002.png");
  {
    Imf::RgbaOutputFile out((camA / "0002.exr").c_str(), width, height, Imf::WRITE_RGBA);
    out.setFrameBuffer(&linear[0][0], 1, width);
    out.writePixels(height);
  }
  cv::Mat grey;
  cv::cvtColor(b0, grey, cv::COLOR_BGR2GRAY);
  fs::remove(camB / "0000.png");
  ASSERT_TRUE(cv::imwrite((camB / "0000.tiff").string(), grey));

  gv::Capture capture(dir);
  EXPECT_EQ(capture.frame_count("walk"), 1) << "frame 0 is a TIFF, frame 1 a JPEG: a sequence is of one kind";
  const auto max_difference = [](const cv::Mat& a, const cv::Mat& b) {
    double m = 0;
    cv::minMaxLoc(cv::abs(a - b) + cv::abs(b - a), nullptr, &m);
    return m;
  };
  EXPECT_EQ(max_difference(capture.image("walk", 0, 0), a0), 0);
  // JPEG is lossy: the frame as another decoder (OpenCV's libjpeg) reads it.
  EXPECT_LE(max_difference(capture.image("walk", 0, 1), cv::imread((camA / "0001.JPG").string())), 2);
  EXPECT_LE(max_difference(capture.image("walk", 0, 2), a2), 1);
  cv::Mat grey_bgr;
  cv::cvtColor(grey, grey_bgr, cv::COLOR_GRAY2BGR);
  EXPECT_EQ(max_difference(capture.image("walk", 1, 0), grey_bgr), 0);

  std::ofstream(camA / "0000.tif", std::ios::trunc) << "not a TIFF";
  expect_error([&] { capture.image("walk", 0, 0); }, "0000.tif", "cannot read");
}

TEST_F(TinyCapture, ReadsVideos) {
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "needs ffmpeg to make a video";
  fs::create_directories(dir / "spin");
  for (int cam = 0; cam < 2; ++cam) {
    const std::string name = cam == 0 ? "camA" : "camB";
    const std::string ext = cam == 0 ? ".avi" : ".mkv";
    // FFV1 in RGB is lossless, so the decoded frames must equal the PNGs exactly.
    const std::string cmd = "ffmpeg -loglevel error -y -framerate 25 -i " + (dir / "walk" / name / "%04d.png").string() +
                            " -c:v ffv1 -pix_fmt bgr0 " + (dir / "spin" / (name + ext)).string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const gv::Capture capture(dir);
  EXPECT_EQ(capture.motions(), (std::vector<std::string>{"spin", "walk"}));
  EXPECT_EQ(capture.frame_count("spin"), 3);
  EXPECT_EQ(capture.image_path("spin", 1, 0), dir / "spin" / "camB.mkv");
  // In order, backwards and again: each must give the frame asked for.
  for (int f : {0, 1, 2, 0, 2, 1})
    for (int cam = 0; cam < 2; ++cam)
      EXPECT_EQ(cv::norm(capture.image("spin", cam, f), frame(cam, f), cv::NORM_INF), 0) << cam << " " << f;
  expect_error([&] { capture.image("spin", 0, 3); }, "camA.avi", "no frame 3 (the video has 3)");
  const fs::path video = dir / "spin" / "camB.mkv";
  std::ofstream(video, std::ios::trunc) << "not a video at all";
  const gv::Capture again(dir);
  expect_error([&] { again.image("spin", 1, 0); }, "camB.mkv", "cannot open video");
}

} // namespace
