#include "tools/gv-key/key.h"

#include "libshared/error.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace gv::key {

namespace {

double median_of(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// A round structuring element of radius r pixels.
cv::Mat disk(int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)); }

// Chromaticity (r, g) = (R, G) / (R + G + B) and brightness (R + G + B) / 765 of a BGR pixel.
Eigen::Vector2d chroma(const cv::Vec3b& p) {
  double s = double(p[0]) + p[1] + p[2] + 3;
  return Eigen::Vector2d((p[2] + 1) / s, (p[1] + 1) / s);
}
double brightness(const cv::Vec3b& p) { return (double(p[0]) + p[1] + p[2]) / 765; }

struct Backdrop {
  bool screen = false;     // a blue or green screen is in the border
  bool dark = false;       // and/or a dark wall
  Eigen::Vector2d mean;    // the screen's chromaticity
  Eigen::Matrix2d inverse; // inverse of its covariance
  double brightness = 0;   // the screen's median brightness
};

std::vector<cv::Vec3b> border_pixels(const cv::Mat& image, double fraction) {
  int w = std::max(2, int(std::lround(fraction * std::min(image.cols, image.rows))));
  std::vector<cv::Vec3b> px;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (y < w || y >= image.rows - w || x < w || x >= image.cols - w) px.push_back(image.at<cv::Vec3b>(y, x));
  return px;
}

std::string describe_colour(const Eigen::Vector2d& c) {
  char s[96];
  std::snprintf(s, sizeof s, "chromaticity r %.2f g %.2f b %.2f", c.x(), c.y(), 1 - c.x() - c.y());
  return s;
}

Backdrop estimate(const cv::Mat& image, const KeyOptions& o, const std::string& file) {
  auto px = border_pixels(image, o.border);
  std::vector<Eigen::Vector2d> bright;
  std::vector<double> level;
  for (const auto& p : px)
    if (brightness(p) >= o.dark) {
      bright.push_back(chroma(p));
      level.push_back(brightness(p));
    }
  Backdrop b;
  b.dark = double(px.size() - bright.size()) >= 0.2 * double(px.size());
  if (bright.size() >= std::max<std::size_t>(16, px.size() / 10)) {
    // Mean and covariance, trimmed of what is not screen (LEDs, a foot at the border, the lit parts of a
    // dark wall) in a few rounds. The first round keeps what lies near the per-axis median, measured in
    // median absolute deviations, so that a second colour in the border cannot widen the screen's spread.
    std::vector<bool> inlier(bright.size(), true);
    {
      Eigen::Vector2d median, spread;
      for (int axis = 0; axis < 2; ++axis) {
        std::vector<double> v;
        for (const auto& c : bright) v.push_back(c[axis]);
        median[axis] = median_of(v);
        for (auto& x : v) x = std::abs(x - median[axis]);
        spread[axis] = 1.4826 * median_of(v) + 1e-3;
      }
      for (std::size_t i = 0; i < bright.size(); ++i)
        inlier[i] = ((bright[i] - median).array() / spread.array()).square().sum() < 9;
    }
    for (int round = 0; round < 4; ++round) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      double n = 0;
      for (std::size_t i = 0; i < bright.size(); ++i)
        if (inlier[i]) mean += bright[i], ++n;
      mean /= n;
      for (std::size_t i = 0; i < bright.size(); ++i)
        if (inlier[i]) cov += (bright[i] - mean) * (bright[i] - mean).transpose();
      cov = cov / n + 1e-4 * Eigen::Matrix2d::Identity();
      b.mean = mean;
      b.inverse = cov.inverse();
      for (std::size_t i = 0; i < bright.size(); ++i) {
        Eigen::Vector2d d = bright[i] - mean;
        inlier[i] = d.dot(b.inverse * d) < 9;
      }
    }
    std::vector<double> kept;
    for (std::size_t i = 0; i < bright.size(); ++i)
      if (inlier[i]) kept.push_back(level[i]);
    b.brightness = median_of(kept);
    double r = b.mean.x(), g = b.mean.y(), bl = 1 - r - g;
    bool blue = bl > 0.4 && bl > r + 0.1 && bl > g + 0.05, green = g > 0.4 && g > r + 0.05 && g > bl + 0.05;
    b.screen = o.screen == "blue" ? blue : o.screen == "green" ? green : blue || green;
    if (!b.screen && !(b.dark && double(bright.size()) < 0.5 * double(px.size())))
      throw Error(file, "the image border is not a " + (o.screen == "auto" ? std::string("blue or green") : o.screen) +
                            " backdrop (" + describe_colour(b.mean) + ")");
  }
  if (!b.screen && !b.dark) throw Error(file, "the image border is neither a blue or green screen nor a dark wall");
  return b;
}

// What the key makes of a pixel.
constexpr unsigned char kScreen = 0, kDark = 1, kPerson = 255;

cv::Mat classify(const cv::Mat& image, const KeyOptions& o, const Backdrop& b) {
  cv::Mat person(image.size(), CV_8UC1);
  const double limit = o.threshold * o.threshold;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const auto& p = image.at<cv::Vec3b>(y, x);
      double level = brightness(p);
      unsigned char label = b.dark && level < o.dark ? kDark : kPerson;
      if (label == kPerson && b.screen && level >= o.shadow * b.brightness) {
        Eigen::Vector2d d = chroma(p) - b.mean;
        if (d.dot(b.inverse * d) < limit) label = kScreen;
      }
      person.at<unsigned char>(y, x) = label;
    }
  return person;
}

// With a clean plate the backdrop is known pixel by pixel: the same chroma test against the plate's own
// pixel, and the same shadow tolerance on brightness.
cv::Mat classify_with_plate(const cv::Mat& image, const KeyOptions& o, const cv::Mat& plate) {
  cv::Mat person(image.size(), CV_8UC1);
  const double sigma = 0.01;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const auto& p = image.at<cv::Vec3b>(y, x);
      const auto& q = plate.at<cv::Vec3b>(y, x);
      double ratio = (brightness(p) + 0.01) / (brightness(q) + 0.01);
      bool same = (chroma(p) - chroma(q)).norm() < o.threshold * sigma && ratio >= o.shadow && ratio <= 1.5;
      int diff = std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
      person.at<unsigned char>(y, x) = same || diff < 12 ? 0 : 255;
    }
  return person;
}

cv::Mat largest_component(const cv::Mat& mask, const std::string& file) {
  cv::Mat labels, stats, centroids;
  int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  double area = best ? stats.at<int>(best, cv::CC_STAT_AREA) : 0;
  if (area < 5e-4 * double(mask.total())) throw Error(file, "nothing in the image stands out from the backdrop");
  if (area > 0.9 * double(mask.total())) throw Error(file, "almost nothing in the image looks like the backdrop");
  return labels == best;
}

// Holes in the person smaller than `fraction` of the image are filled: specks of the person's own colours
// that the key took for backdrop. A hole that shows the screen itself (most of its pixels of the screen's
// chroma and brightness in `labels`) stays open whatever its size: it is a narrow gap of backdrop between
// the legs or between an arm and the body, and a gap filled here is volume no camera can carve away. With
// a clean plate (no labels) the size alone decides.
void fill_small_holes(cv::Mat& mask, double fraction, const cv::Mat& labels) {
  cv::Mat holes = 255 - mask, components, stats, centroids;
  int n = cv::connectedComponentsWithStats(holes, components, stats, centroids, 4, CV_32S);
  std::vector<int> screen(n, 0);
  if (!labels.empty())
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x)
        if (labels.at<unsigned char>(y, x) == kScreen) ++screen[components.at<int>(y, x)];
  for (int i = 1; i < n; ++i) {
    int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    int area = stats.at<int>(i, cv::CC_STAT_AREA);
    bool touches_border = x == 0 || y == 0 || x + w == mask.cols || y + h == mask.rows;
    bool shows_screen = 2 * screen[i] > area;
    if (!touches_border && !shows_screen && area < fraction * double(mask.total())) mask.setTo(255, components == i);
  }
}

// One of grabCut's colour models: a mixture of five Gaussians in RGB, read from the row of weights,
// means and covariances that cv::grabCut hands back.
class ColourModel {
public:
  explicit ColourModel(const cv::Mat& model) {
    const double* w = model.ptr<double>(0);
    const double* m = w + 5;
    const double* c = m + 15;
    for (int k = 0; k < 5; ++k) {
      if (w[k] <= 0) continue;
      Eigen::Matrix3d cov;
      for (int i = 0; i < 9; ++i) cov(i / 3, i % 3) = c[9 * k + i];
      mean_.emplace_back(m[3 * k], m[3 * k + 1], m[3 * k + 2]);
      inverse_.push_back(cov.inverse());
      scale_.push_back(w[k] / std::sqrt(std::pow(2 * M_PI, 3) * cov.determinant()));
    }
  }
  double log_density(const cv::Vec3b& p) const {
    double sum = 0;
    for (std::size_t k = 0; k < mean_.size(); ++k) {
      Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean_[k];
      sum += scale_[k] * std::exp(-0.5 * d.dot(inverse_[k] * d));
    }
    return std::log(sum + 1e-300);
  }

private:
  std::vector<Eigen::Vector3d> mean_;
  std::vector<Eigen::Matrix3d> inverse_;
  std::vector<double> scale_;
};

// The smoothness term lets GrabCut carry the person across a patch of backdrop that it encloses (wall
// between an arm and the body) when the colour models hardly tell that patch apart. Each connected
// region GrabCut adds to the key stays only if the person's colour model explains it better than the
// backdrop's, on average by at least `support` nats a pixel.
void keep_supported(cv::Mat& cut, const cv::Mat& key, const cv::Mat& colour, const cv::Mat& fgd, const cv::Mat& bgd,
                    double support) {
  const ColourModel person(fgd), backdrop(bgd);
  cv::Mat added = cut & ~key, regions;
  int n = cv::connectedComponents(added, regions, 8, CV_32S);
  std::vector<double> ratio(std::size_t(n), 0.0), count(std::size_t(n), 0.0);
  for (int y = 0; y < cut.rows; ++y)
    for (int x = 0; x < cut.cols; ++x)
      if (int i = regions.at<int>(y, x); i > 0) {
        const auto& p = colour.at<cv::Vec3b>(y, x);
        ratio[std::size_t(i)] += person.log_density(p) - backdrop.log_density(p);
        ++count[std::size_t(i)];
      }
  for (int y = 0; y < cut.rows; ++y)
    for (int x = 0; x < cut.cols; ++x)
      if (int i = regions.at<int>(y, x); i > 0 && ratio[std::size_t(i)] < support * count[std::size_t(i)])
        cut.at<unsigned char>(y, x) = 0;
}

// GrabCut (Rother, Kolmogorov & Blake 2004) in a band around the keyed person. The key is sure where it
// is far from its outline: deep inside the person, and beyond the band. Within the band the colour
// models and the smoothness term decide, which recovers what the key cannot tell from the backdrop by
// brightness or chroma alone (dark hair against a dark wall, shaded clothes against a lit floor) and
// drops what it wrongly attached (a lit grid line on the wall).
cv::Mat grabcut(const cv::Mat& image, const cv::Mat& person, const cv::Mat& labels, const KeyOptions& o) {
  // Thin things the key attached to the person (a lit grid line) are no seed: the band and the sure
  // person grow from the person opened by the core's radius.
  int r = int(std::lround(o.core));
  cv::Mat body;
  cv::morphologyEx(person, body, cv::MORPH_OPEN, disk(r));
  if (cv::countNonZero(body) == 0) body = person;
  cv::Rect box = cv::boundingRect(body);
  int band = std::max(2, int(std::lround(o.band * box.height)));
  cv::Rect roi = cv::Rect(box.x - band - 2, box.y - band - 2, box.width + 2 * band + 4, box.height + 2 * band + 4) &
                 cv::Rect(0, 0, image.cols, image.rows);
  // The colour models see the image through a tone curve that lifts the shadows, where camera noise is
  // small in absolute terms and dark hair differs from a dark wall by a few levels only.
  cv::Mat lut(1, 256, CV_8UC1), toned;
  for (int i = 0; i < 256; ++i) lut.at<unsigned char>(i) = cv::saturate_cast<unsigned char>(255 * std::pow(i / 255.0, o.gamma));
  cv::LUT(image(roi), lut, toned);
  cv::Mat inside, outside;
  cv::distanceTransform(body(roi), inside, cv::DIST_L2, 3);
  cv::distanceTransform(255 - body(roi), outside, cv::DIST_L2, 3);
  // Dark pixels close to the person start as probable person, so that its colour model holds the dark
  // parts (hair) the key gave to the wall; the wall that this lets in is dropped again by
  // keep_supported. The image border, where the backdrop was read, stays backdrop unless the key saw
  // the person there.
  const float dark_reach = float(o.dark_reach * band);
  const int margin = std::max(2, int(std::lround(o.border * std::min(image.cols, image.rows))));
  auto edge = [&](int x, int y) { return x < margin || y < margin || x >= image.cols - margin || y >= image.rows - margin; };
  cv::Mat trimap(roi.size(), CV_8UC1);
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x) {
      unsigned char label = labels.at<unsigned char>(y + roi.y, x + roi.x), t;
      float out = outside.at<float>(y, x);
      if (inside.at<float>(y, x) > o.core) t = cv::GC_FGD;
      else if (out > band || (label != kPerson && edge(x + roi.x, y + roi.y))) t = cv::GC_BGD;
      else if (label == kPerson) t = cv::GC_PR_FGD;
      else if (label == kDark && out <= dark_reach) t = cv::GC_PR_FGD;
      else t = cv::GC_PR_BGD;
      trimap.at<unsigned char>(y, x) = t;
    }
  // The graph cut's cost grows with the window's area: large windows are cut at a reduced scale, and
  // the outline found there is brought back by linear interpolation.
  double scale = std::min(1.0, std::sqrt(o.pixels / roi.area()));
  cv::Mat colour = toned, seeds = trimap;
  if (scale < 1) {
    cv::Size size(std::max(1, int(std::lround(roi.width * scale))), std::max(1, int(std::lround(roi.height * scale))));
    cv::resize(colour, colour, size, 0, 0, cv::INTER_AREA);
    cv::resize(trimap, seeds, size, 0, 0, cv::INTER_NEAREST);
  }
  // grabCut seeds its colour models with k-means on OpenCV's per-thread generator: a fixed state makes
  // the mask the same whichever thread keys the image.
  cv::theRNG().state = 0x6776;
  cv::Mat bgd, fgd;
  cv::grabCut(colour, seeds, cv::Rect(), bgd, fgd, o.iterations, cv::GC_INIT_WITH_MASK);
  cv::Mat cut = (seeds & 1) != 0;
  if (scale < 1) {
    cv::resize(cut, cut, roi.size(), 0, 0, cv::INTER_LINEAR);
    cut = cut >= 128;
  }
  keep_supported(cut, person(roi), toned, fgd, bgd, o.support);
  cv::Mat out = cv::Mat::zeros(person.size(), CV_8UC1);
  cut.copyTo(out(roi));
  return out;
}

// Half-coverage along the outline: each pixel of a thin band around it is unmixed against the mean
// colours of the sure person and sure backdrop pixels near it.
// Each pixel of the outline takes the colours of the nearest sure person and sure backdrop: those of a
// 5×5 window, one pixel in from the key's edge on either side. A wider window or a deeper margin mixes in
// colours from across a narrow gap or from the next stripe of a shirt, and the coverage estimate then
// fills gaps and bites into limbs (on gv-synth at 360×288, 11×11 two pixels in: IoU 0.984, worst view
// 0.962; 5×5 one pixel in: 0.993 and 0.983). Pixels with no sure pixel of either side in reach, or with
// the two colours too alike to tell apart, keep the key's answer.
void refine_outline(cv::Mat& mask, const cv::Mat& image) {
  cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::Mat sure_person, sure_backdrop;
  cv::erode(mask, sure_person, kernel);
  cv::erode(255 - mask, sure_backdrop, kernel);
  cv::Mat colour, wp, wb, fp, fb;
  image.convertTo(colour, CV_32FC3);
  sure_person.convertTo(wp, CV_32F, 1.0 / 255);
  sure_backdrop.convertTo(wb, CV_32F, 1.0 / 255);
  cv::Mat cp, cb, wp3, wb3;
  cv::merge(std::vector<cv::Mat>{wp, wp, wp}, wp3);
  cv::merge(std::vector<cv::Mat>{wb, wb, wb}, wb3);
  const cv::Size window(5, 5);
  cv::boxFilter(colour.mul(wp3), fp, -1, window, cv::Point(-1, -1), false);
  cv::boxFilter(colour.mul(wb3), fb, -1, window, cv::Point(-1, -1), false);
  cv::boxFilter(wp, cp, -1, window, cv::Point(-1, -1), false);
  cv::boxFilter(wb, cb, -1, window, cv::Point(-1, -1), false);
  cv::Mat out = mask.clone();
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      if (sure_person.at<unsigned char>(y, x) || sure_backdrop.at<unsigned char>(y, x)) continue;
      float np = cp.at<float>(y, x), nb = cb.at<float>(y, x);
      if (np < 0.5f || nb < 0.5f) continue;
      cv::Vec3f F = fp.at<cv::Vec3f>(y, x) / np, B = fb.at<cv::Vec3f>(y, x) / nb, C = colour.at<cv::Vec3f>(y, x);
      cv::Vec3f FB = F - B;
      double contrast = FB.dot(FB);
      if (contrast < 400) continue;
      double alpha = (C - B).dot(FB) / contrast;
      out.at<unsigned char>(y, x) = alpha >= 0.5 ? 255 : 0;
    }
  mask = out;
}

} // namespace

cv::Mat key(const cv::Mat& image, const KeyOptions& o, const cv::Mat& plate, const std::string& file) {
  if (image.empty() || image.type() != CV_8UC3) throw Error(file, "not an 8-bit colour image");
  cv::Mat mask, labels;
  if (!plate.empty()) {
    if (plate.size() != image.size() || plate.type() != CV_8UC3)
      throw Error(file, "the clean plate's size or type differs from the image's");
    mask = classify_with_plate(image, o, plate);
  } else {
    labels = classify(image, o, estimate(image, o, file));
    mask = labels == kPerson;
  }
  if (o.open > 0)
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, disk(o.open));
  if (o.close > 0)
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, disk(o.close));
  mask = largest_component(mask, file);
  fill_small_holes(mask, o.holes, labels);
  // GrabCut's sure person is the key opened by the core's radius, so a person whose limbs are no wider
  // than that opening (an arm is about 3% of a person's height) would lose them; and a person only a few
  // dozen pixels tall leaves the band too thin for its colour models. The key stands there.
  const double height = cv::boundingRect(mask).height;
  if (o.iterations > 0 && !labels.empty() && o.band * height >= 4 && 0.03 * height > 2 * o.core + 1) {
    mask = largest_component(grabcut(image, mask, labels, o), file);
    fill_small_holes(mask, o.holes, labels);
  }
  if (o.refine) {
    refine_outline(mask, image);
    mask = largest_component(mask, file);
  }
  if (o.grow > 0)
    cv::dilate(mask, mask, disk(o.grow));
  return mask;
}

} // namespace gv::key
