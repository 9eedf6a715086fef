#pragma once
// The spherical kernel of a vertex's 1-ring: the points p on the unit sphere from which every face of the
// ring is positively oriented, det[p, a, b] > 0 for each ring edge (a, b). It is the intersection of the
// sphere with a convex cone, so a segment between two points of the kernel stays inside it (after
// normalising): moves are checked once, at their end.
#include "tools/gv-sphmap/progressive_mesh.h"

#include <utility>
#include <vector>

namespace gv::sphmap {

using RingEdge = std::pair<Vec3, Vec3>;

// True when p lies strictly inside the kernel of the ring (see spherical_positive()).
bool in_kernel(const Vec3& p, const std::vector<RingEdge>& ring);

// A point well inside the kernel of the ring of a vertex just split off `anchor` (the position of the
// vertex it was collapsed into, itself one of the ring's vertices): the centroid of the kernel polygon in
// the gnomonic projection about the ring's centre, where great circles are straight lines and the kernel
// is the intersection of the edges' half-planes. Where that polygon is too thin to trust, a point close to
// the anchor, which a split always leaves inside the kernel, moved towards the ring's centroid as far as
// the kernel allows.
Vec3 split_position(const Vec3& anchor, const std::vector<RingEdge>& ring);

} // namespace gv::sphmap
