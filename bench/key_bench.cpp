// key_bench CAPTURE MOTION FRAME... — gv-key's masks of a gv-synth capture against its true masks
// (CAPTURE/MOTION/mask/<camera>/F.png against CAPTURE/truth/MOTION/mask/<camera>/F.png): the mean IoU
// over every view of the frames, the worst view and which it is, and the pixels wrongly taken for person
// (phantoms the hull can never carve) and wrongly dropped, per view on average. Rows for scripts/bench.
#include "formats/png.h"
#include "libshared/error.h"

#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

int main(int argc, char** argv) try {
  if (argc < 4) {
    std::fprintf(stderr, "usage: key_bench CAPTURE MOTION FRAME...\n");
    return 2;
  }
  namespace fs = std::filesystem;
  fs::path capture = argv[1];
  std::string motion = argv[2];
  double sum = 0, worst = 2, added = 0, dropped = 0;
  std::string worst_view;
  int views = 0;
  for (int a = 3; a < argc; ++a) {
    char name[16];
    std::snprintf(name, sizeof name, "%04d.png", std::stoi(argv[a]));
    for (const auto& camera : fs::directory_iterator(capture / "truth" / motion / "mask")) {
      cv::Mat truth = gv::read_png(camera.path() / name, gv::PngChannels::grey) >= 128;
      cv::Mat keyed =
          gv::read_png(capture / motion / "mask" / camera.path().filename() / name, gv::PngChannels::grey) >= 128;
      double inter = cv::countNonZero(truth & keyed), uni = cv::countNonZero(truth | keyed);
      double iou = uni > 0 ? inter / uni : 1;
      sum += iou;
      added += cv::countNonZero(keyed & ~truth);
      dropped += cv::countNonZero(truth & ~keyed);
      ++views;
      if (iou < worst) {
        worst = iou;
        worst_view = camera.path().filename().string() + "/" + name;
      }
    }
  }
  if (views == 0) throw gv::Error(capture.string(), "no true masks of " + motion);
  std::printf("iou_mean\t%.4f\t\niou_worst\t%.4f\t%s\nphantom_pixels\t%.0f\tper view\nmissed_pixels\t%.0f\tper view\n",
              sum / views, worst, worst_view.c_str(), added / views, dropped / views);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "key_bench: %s\n", e.what());
  return 1;
}
