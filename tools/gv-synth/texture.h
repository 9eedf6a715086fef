#pragma once
// The actor's colours: albedo of a point of the skin, given where it sits in the rest pose (its material
// coordinate) and the bone it belongs to. Detail at several scales (stripes of several centimetres, a
// weave of a few millimetres, blotches of decimetres) gives photo-consistency something to match.
#include "tools/gv-synth/actor.h"

#include <Eigen/Core>

namespace gv::synth {

// Linear RGB in [0, 1].
Eigen::Vector3d albedo(const Actor& actor, int bone, const Eigen::Vector3d& material);

} // namespace gv::synth
