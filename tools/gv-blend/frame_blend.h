#pragma once
// One blended frame of the paper's §5: the frame shown (the target, whose pixels are kept) and a frame of
// the clip it joins (the source), both with their root motion taken out, put into correspondence by
// spherical matching (libshared/geometry_image_match.h) and mixed linearly, so that each pixel mixes two
// points of the body that correspond. Without the match, the control of the seam figure, pixel j of one
// image is mixed with pixel j of the other: unrelated points where the parameterizations differ.
#include "formats/geometry_image.h"
#include "libshared/spherical_matching.h"

#include <string>

namespace gv::blend {

enum class Method { match, pixel, cut };

// (1 − w)·target + w·source at the target's pixels: positions, normals (renormalised) and colours; the
// result carries no further channels. `w` in [0, 1]. `report`, when given, receives the match's. Errors
// name target_name or source_name.
GeometryImage blend_frames(const GeometryImage& target, const std::string& target_name, const GeometryImage& source,
                           const std::string& source_name, double w, Method method, const match::MatchOptions& options,
                           match::MatchReport* report = nullptr);

} // namespace gv::blend
