#pragma once
// Matching on geometry images (gv-match, gv-blend): SOURCE's surface resampled at TARGET's pixels through the spherical
// matching of spherical_matching.h, so that pixel j of the result is the point of SOURCE matched to pixel
// j of TARGET: positions, normals, colours and every further channel SOURCE carries, plus the
// correspondence itself (S.X S.Y S.Z: the point of SOURCE's canonical sphere that pixel j came from) and,
// in the header, what the match found (match:rotation, match:yaw, match:energy, match:iterations,
// match:flips) and which pair it was (match:source, match:target: fingerprints of the two images' positions).
// Images of 255² (the paper's size) are matched on the 257² grid and resampled back.
#include "formats/geometry_image.h"
#include "libshared/spherical_matching.h"

#include <string>

namespace gv::match {

// An input and the name its errors are reported under.
struct NamedImage {
  const GeometryImage& image;
  std::string path;
};

// Throws gv::Error(path, reason) for an image that cannot be matched: a size that is neither 2^k + 1 nor
// 255, seams that do not hold, non-finite values, an inside-out surface (negative signed volume), units
// other than the other image's; for an `init` that is not a match onto this target.
GeometryImage match_images(const NamedImage& source, const NamedImage& target, const MatchOptions& options,
                           MatchReport& report, const NamedImage* init = nullptr);

// The fingerprint of an image's positions (64-bit FNV-1a of their bytes, in hex), that names a pair.
std::string fingerprint(const GeometryImage& image);

} // namespace gv::match
