// gv-key's accuracy, measured: mean IoU against the true masks of a 10-camera synthetic capture and
// against the silhouettes shipped with the Tsinghua dome set. The figures are printed; the floors sit
// just under what gv-key reaches (synthetic 0.997; Tsinghua 0.957 with the defaults and 0.961 with
// --grow 1, since those silhouettes are drawn about a pixel outside the person's edge).
#include "libshared/error.h"
#include "tools/gv-key/key.h"
#include "tools/gv-synth/actor.h"
#include "tools/gv-synth/motion.h"
#include "tools/gv-synth/render.h"
#include "tools/gv-synth/studio.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>

namespace {

double iou(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat A = a >= 128, B = b >= 128;
  double inter = cv::countNonZero(A & B), uni = cv::countNonZero(A | B);
  return uni > 0 ? inter / uni : 1;
}

cv::Mat blue_image(int w, int h) { return cv::Mat(h, w, CV_8UC3, cv::Scalar(160, 50, 25)); }

} // namespace

TEST(Key, SyntheticCaptureIoU) {
  using namespace gv::synth;
  Actor actor = make_actor(1);
  gv::Rig rig = studio_rig(10, 720, 576);
  double sum = 0, worst = 1;
  int n = 0;
  for (const char* name : {"walk"}) {
    Motion m = make_motion(actor, name, 1, 12);
    gv::Mesh posed = pose_mesh(actor, m.poses.back());
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      View v = render_view(rig.cameras[c], make_backdrop(rig.cameras[c]), actor, posed, {}, 7 + c);
      double x = iou(gv::key::key(v.image, {}), v.mask);
      sum += x;
      worst = std::min(worst, x);
      ++n;
    }
  }
  std::printf("gv-key mean IoU on a 10-camera 720x576 synthetic capture (walk, frame 11): %.4f (worst %.4f)\n",
              sum / n, worst);
  EXPECT_GE(sum / n, 0.995);
}

// The narrow gaps of backdrop between the legs and between an arm and the body stay open: a gap the key
// fills is a phantom no camera can carve. Small views (360×288: a person ~120 pixels tall, gaps a pixel or
// two wide) with the renderer's antialiasing, and 720×576 without it, walk frames 0 and 1: every view's
// IoU against the true mask (was 0.977, worst 0.928, and 0.987, worst 0.968, before gaps that show the
// screen were kept open and the outline took its colours from nearer).
TEST(Key, NarrowGapsStayOpen) {
  using namespace gv::synth;
  struct Case { int width, height, supersampling; unsigned seed; };
  for (Case k : {Case{360, 288, 3, 3}, Case{720, 576, 1, 5}}) {
    Actor actor = make_actor(k.seed);
    gv::Rig rig = studio_rig(10, k.width, k.height);
    Motion m = make_motion(actor, "walk", k.seed, 2);
    double sum = 0, worst = 1;
    int n = 0;
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      Backdrop backdrop = make_backdrop(rig.cameras[c]);
      for (std::size_t f = 0; f < m.poses.size(); ++f) {
        gv::Mesh posed = pose_mesh(actor, m.poses[f]);
        View v = render_view(rig.cameras[c], backdrop, actor, posed, {}, 11 * c + f,
                             k.supersampling);
        double x = iou(gv::key::key(v.image, {}), v.mask);
        sum += x;
        worst = std::min(worst, x);
        ++n;
      }
    }
    std::printf("%dx%d, supersampling %d: mean IoU %.4f, worst view %.4f\n", k.width, k.height, k.supersampling,
                sum / n, worst);
    EXPECT_GE(sum / n, 0.99) << k.width << "x" << k.height;
    EXPECT_GE(worst, 0.97) << k.width << "x" << k.height;
  }
}

TEST(Key, TsinghuaDomeIoU) {
  std::filesystem::path dir = std::filesystem::path(GV_SOURCE_DIR) / "../shared/data/tsinghua_dome_wd2";
  if (!std::filesystem::exists(dir / "images")) GTEST_SKIP() << "needs " << dir.string();
  gv::key::KeyOptions grown;
  grown.grow = 1;
  double sum = 0, sum_grown = 0, worst = 1;
  int n = 0;
  for (int c = 0; c < 20; ++c) {
    std::string stem = "WD2_" + std::to_string(c) + "_00020";
    cv::Mat image = cv::imread((dir / "images" / (stem + ".png")).string(), cv::IMREAD_COLOR);
    cv::Mat truth = cv::imread((dir / "silhouettes" / (stem + "_segmented.png")).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(image.empty());
    ASSERT_FALSE(truth.empty());
    double x = iou(gv::key::key(image, {}), truth);
    sum += x;
    sum_grown += iou(gv::key::key(image, grown), truth);
    worst = std::min(worst, x);
    ++n;
  }
  std::printf("gv-key mean IoU on tsinghua_dome_wd2 (20 views): %.4f (worst %.4f); with --grow 1: %.4f\n", sum / n,
              worst, sum_grown / n);
  EXPECT_GE(sum / n, 0.955);
  EXPECT_GE(sum_grown / n, 0.958);
}

// In views 3 and 4 of the Tsinghua set an arm encloses a patch of dark wall that GrabCut's smoothness
// term gives to the person; the colour models' support for each added region takes it back.
TEST(Key, TsinghuaEnclosedWallStaysBackdrop) {
  std::filesystem::path dir = std::filesystem::path(GV_SOURCE_DIR) / "../shared/data/tsinghua_dome_wd2";
  if (!std::filesystem::exists(dir / "images")) GTEST_SKIP() << "needs " << dir.string();
  gv::key::KeyOptions all;
  all.support = -20; // keeps every region GrabCut adds
  for (int c : {3, 4}) {
    std::string stem = "WD2_" + std::to_string(c) + "_00020";
    cv::Mat image = cv::imread((dir / "images" / (stem + ".png")).string(), cv::IMREAD_COLOR);
    cv::Mat truth = cv::imread((dir / "silhouettes" / (stem + "_segmented.png")).string(), cv::IMREAD_GRAYSCALE) >= 128;
    ASSERT_FALSE(image.empty());
    ASSERT_FALSE(truth.empty());
    int kept = cv::countNonZero((gv::key::key(image, all) >= 128) & ~truth);
    int supported = cv::countNonZero((gv::key::key(image, {}) >= 128) & ~truth);
    std::printf("view %d: %d pixels of backdrop taken for person with every region GrabCut adds, %d with the supported ones\n",
                c, kept, supported);
    EXPECT_LT(supported, 0.4 * kept) << "view " << c;
  }
}

TEST(Key, RefusesAnImageThatIsNotABackdrop) {
  cv::Mat grey(72, 96, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(grey, cv::Rect(30, 20, 20, 30), cv::Scalar(20, 30, 200), cv::FILLED);
  try {
    gv::key::key(grey, {}, cv::Mat(), "grey.png");
    FAIL() << "a grey image was keyed";
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), "grey.png");
    EXPECT_NE(e.reason().find("not a blue or green backdrop"), std::string::npos) << e.reason();
  }
}

TEST(Key, RefusesAnEmptyScreen) { EXPECT_THROW(gv::key::key(blue_image(96, 72), {}), gv::Error); }

TEST(Key, FindsAPersonShapedBlob) {
  cv::Mat image = blue_image(96, 72);
  cv::ellipse(image, cv::Point(48, 36), cv::Size(10, 25), 0, 0, 360, cv::Scalar(40, 80, 200), cv::FILLED);
  cv::Mat truth(72, 96, CV_8UC1, cv::Scalar(0));
  cv::ellipse(truth, cv::Point(48, 36), cv::Size(10, 25), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  EXPECT_GT(iou(gv::key::key(image, {}), truth), 0.97);
}

TEST(Key, ShadowsStayBackdrop) {
  cv::Mat image = blue_image(96, 72);
  cv::rectangle(image, cv::Rect(10, 50, 70, 15), cv::Scalar(80, 25, 12), cv::FILLED); // half as bright
  cv::rectangle(image, cv::Rect(44, 10, 8, 40), cv::Scalar(30, 120, 220), cv::FILLED);
  cv::Mat mask = gv::key::key(image, {});
  EXPECT_EQ(cv::countNonZero(mask(cv::Rect(10, 55, 30, 10))), 0);
  EXPECT_GT(cv::countNonZero(mask(cv::Rect(44, 10, 8, 40))), 300);
}

// A person with dark hair in front of a dark wall above a green floor: the key gives the hair to the
// wall, GrabCut gives it back.
TEST(Key, DarkHairAgainstADarkWall) {
  cv::Mat image(240, 160, CV_8UC3, cv::Scalar(10, 11, 10));
  cv::rectangle(image, cv::Rect(0, 150, 160, 90), cv::Scalar(40, 130, 45), cv::FILLED);
  cv::Mat noise(image.size(), CV_8UC3);
  cv::RNG(1).fill(noise, cv::RNG::NORMAL, 0, 2); // its own generator: GrabCut reseeds OpenCV's shared one
  cv::add(image, noise, image);
  cv::rectangle(image, cv::Rect(65, 70, 30, 150), cv::Scalar(40, 40, 200), cv::FILLED); // red clothes
  cv::circle(image, cv::Point(80, 55), 14, cv::Scalar(110, 150, 200), cv::FILLED);      // the face
  cv::ellipse(image, cv::Point(80, 44), cv::Size(16, 10), 0, 180, 360, cv::Scalar(12, 17, 26), cv::FILLED); // hair
  cv::Rect hair(70, 36, 20, 6);
  gv::key::KeyOptions without;
  without.iterations = 0;
  EXPECT_LT(cv::countNonZero(gv::key::key(image, without)(hair)), hair.area() / 4);
  gv::key::KeyOptions with; // the whole band and a thin core: this person is small, the hair thick
  with.dark_reach = 1;
  with.core = 1;
  EXPECT_GT(cv::countNonZero(gv::key::key(image, with)(hair)), hair.area() * 3 / 4);
}

TEST(Key, CleanPlate) {
  cv::Mat plate = blue_image(96, 72);
  cv::rectangle(plate, cv::Rect(0, 0, 96, 20), cv::Scalar(20, 200, 30), cv::FILLED); // a green band
  cv::Mat image = plate.clone();
  cv::rectangle(image, cv::Rect(40, 10, 12, 40), cv::Scalar(30, 120, 220), cv::FILLED);
  cv::Mat mask = gv::key::key(image, {}, plate);
  EXPECT_EQ(cv::countNonZero(mask), 12 * 40);
}
