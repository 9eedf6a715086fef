// image OUT.png WxH R,G,B [R,G,B]: a flat colour, and optionally a box of the second colour in the
// middle (a quarter of the image): backdrops and not-backdrops for gv-key's cases.
#include "tests/testgen/testgen.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <stdexcept>

namespace {

cv::Scalar colour(const std::string& s) {
  int r, g, b;
  if (std::sscanf(s.c_str(), "%d,%d,%d", &r, &g, &b) != 3) throw std::runtime_error("colour must be R,G,B: " + s);
  return cv::Scalar(b, g, r);
}

int image(const std::vector<std::string>& args) {
  int w, h;
  if (args.size() < 3 || std::sscanf(args[1].c_str(), "%dx%d", &w, &h) != 2) throw std::runtime_error("usage: image OUT.png WxH R,G,B [R,G,B]");
  cv::Mat m(h, w, CV_8UC3, colour(args[2]));
  if (args.size() > 3) cv::rectangle(m, cv::Rect(w / 4, h / 4, w / 2, h / 2), colour(args[3]), cv::FILLED);
  if (!cv::imwrite(args[0], m)) throw std::runtime_error("cannot write " + args[0]);
  return 0;
}

} // namespace

GV_TESTGEN("image", "OUT.png WxH R,G,B [R,G,B]", image);
