#pragma once
// gv-key's segmentation: chroma keying of a person against a blue or green screen, or against the dark
// wall and coloured floor of a studio like the Tsinghua dome.
//
// 1. The backdrop model comes from the image's border (or from a clean plate): the border's pixels
//    brighter than `dark` give the screen's chromaticity (mean and covariance, outliers trimmed); if a
//    good share of the border is darker than that, dark pixels count as backdrop too.
// 2. A pixel is backdrop when its chromaticity is within `threshold` (Mahalanobis) of the screen's and
//    its brightness is at least `shadow` times the screen's (shadows change brightness, not chroma), or
//    when it is dark and the backdrop has a dark part.
// 3. Morphological opening and closing, the largest connected component as the person, small holes
//    filled.
// 4. GrabCut in a band around that person, seeded from the key as a trimap: deep inside the person is
//    sure person, beyond the band sure backdrop, and in between the colour models and the smoothness
//    term decide (dark hair against a dark wall, shaded clothes, grid lines the key attached). The image
//    border stays backdrop. Each region GrabCut adds to the key stays only if the person's colour model
//    explains it better than the backdrop's by `support` nats a pixel on average, so that wall the
//    smoothness term carried in (between an arm and the body) goes back to the backdrop.
// 5. Along the outline each pixel's coverage is estimated from the local person and backdrop colours
//    (α = (C−B)·(F−B)/|F−B|²); pixels with α ≥ 0.5 are person, like a renderer's half-coverage rule.
// 6. Optionally the mask is grown by a few pixels, for silhouettes that are drawn outside the edge.
#include <opencv2/core.hpp>

#include <string>

namespace gv::key {

struct KeyOptions {
  std::string screen = "auto"; // "blue", "green" or "auto" (whichever the border shows)
  double border = 0.03;        // width of the border band, as a fraction of the smaller image side
  double threshold = 6;        // chroma distance (in the screen's standard deviations) beyond which a pixel is person
  double shadow = 0.3;         // darkest fraction of the screen's brightness still taken for screen
  double dark = 0.09;          // brightness (0..1) below which a pixel is dark
  int open = 1, close = 0;     // radii in pixels of the clean-up
  double holes = 0.002;        // holes smaller than this fraction of the image are filled
  int iterations = 4;          // GrabCut rounds in the band around the keyed person (0: none)
  double band = 0.08;          // that band's width, as a fraction of the person's height
  double dark_reach = 1;       // dark pixels this far into the band (fraction of its width) start as probable person
  double support = 0.5;        // mean log-likelihood ratio (nats a pixel) a region GrabCut adds must reach
  double core = 3;             // depth in pixels beyond which the keyed person is sure person
  double gamma = 0.6;          // tone curve under which GrabCut compares colours (1: none)
  double pixels = 1.5e5;       // GrabCut windows larger than this many pixels are cut at a reduced scale
  int grow = 0;                // radius in pixels by which the final mask is dilated
  bool refine = true;          // the coverage estimate along the outline
};

// image: 8-bit BGR. plate: empty or a clean plate of the same size. Returns an 8-bit mask, 255 = person.
// Throws gv::Error(file, reason) when the border is not a backdrop (no blue or green screen and no dark
// wall), when nothing stands out from the backdrop, or when everything does.
cv::Mat key(const cv::Mat& image, const KeyOptions& options, const cv::Mat& plate = cv::Mat(),
            const std::string& file = "");

} // namespace gv::key
