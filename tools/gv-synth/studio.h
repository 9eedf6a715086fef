#pragma once
// gv-synth's studio (the paper's §3.1): cameras in a ring around a 3 m × 2 m × 2 m capture volume plus a
// few higher ones looking down, and a blue backdrop and floor with uneven lighting.
#include "formats/rig.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>

namespace gv::synth {

// n cameras of width × height: n − n/5 on an ellipse around the volume at 1.9 m, n/5 at 3.2 m between
// them, all aimed at its middle; focal length 0.9 × width; radial distortion k1 on every camera.
// Names cam00, cam01, …
Rig studio_rig(int n, int width, int height, double k1 = 0);

// What a camera sees of the studio without the actor, computed once per camera: the lit colour of the
// backdrop or floor behind each pixel (linear RGB, CV_32FC3) and, where the floor is seen, the floor
// point (CV_32FC2; NaN on the backdrop), where the actor's shadow falls.
struct Backdrop {
  cv::Mat colour, floor;
};
Backdrop make_backdrop(const Camera& camera);

} // namespace gv::synth
