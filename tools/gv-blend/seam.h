#pragma once
// The seam figure of a motion graph: at every crossing the player can make (a cyclic clip's end back to its
// start, a clip left for a transition, a transition's end into the clip it enters), the change between the
// two frames shown on either side of it, as the player places them (libshared/root_placement.h), against
// the clip's own change from frame to frame around it. The change between two frames is the 99th
// percentile of the symmetric point-to-surface distance between their surfaces, which holds whatever
// their parameterizations; 1 is a crossing no one sees.
#include "formats/geometry_image.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace gv::blend {

// The change between two surfaces of one size, b moved by `b_to_a` first: the 99th percentile of the
// distances from each one's pixels to the other's triangles.
double surface_change(const GeometryImage& a, const GeometryImage& b,
                      const Eigen::Isometry3d& b_to_a = Eigen::Isometry3d::Identity());

struct Crossing {
  std::string name;     // "walk: end → start", "walk → walk-jog", "walk-jog → jog"
  double change = 0;    // metres, across the crossing
  double motion = 0;    // metres: the median change of the in-clip frame pairs around it (up to 4 on each side)
  double ratio() const { return motion > 0 ? change / motion : 0; }
};

// Reads the graph and its videos; `rig` (cameras.yaml, or empty for z up) gives the floor the roots are on.
// The clips' own motion is measured on `reference` when given: a graph of the same clips, frames and
// crossings (gv-blend --method cut's), so that blends compared with one another are measured against one
// motion, the captured one, not against the frames they blended. Throws gv::Error naming the file at fault.
std::vector<Crossing> measure_seams(const std::string& graph, const std::string& rig, const std::string& reference = "");

} // namespace gv::blend
