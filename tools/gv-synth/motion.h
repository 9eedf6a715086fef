#pragma once
// The motions gv-synth films, at 25 frames a second: cyclic idle, walk and jog, a kick, and the
// transitions between them. Each is a smooth function of time: joint angles from a few harmonics, the
// root moving along +x, the feet kept on the floor, and the hem swinging on a damped spring driven by
// the pelvis. The seed changes amplitudes and cycle lengths a little. The performance (performance.h)
// says how the actor gives them: exactly (a cyclic clip is one exact cycle: the frame after the last is
// the first again, the root moved on by the cycle's displacement), or varied as a real actor's are.
#include "tools/gv-synth/performance.h"
#include "tools/gv-synth/pose.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gv::synth {

inline constexpr double kFrameRate = 25;

// idle walk jog kick idle-walk walk-idle walk-jog jog-walk.
const std::vector<std::string>& motion_names();
bool is_motion(const std::string& name);

struct Motion {
  std::string name;
  int cycle = 0;                         // frames in one cycle (a varied take's mean); 0 if not cyclic
  int natural_frames = 0;                // one cycle, or the whole motion
  Eigen::Vector3d cycle_displacement = Eigen::Vector3d::Zero(); // root travel over one cycle (the mean)
  std::vector<Pose> poses;               // per frame
  std::array<std::vector<int>, 2> heel_strikes; // frames where the left (0) and right (1) heel lands
};

// frames = 0: the natural length (a varied cyclic motion: three cycles). Throws
// gv::Error("", ...) for an unknown name.
Motion make_motion(const Actor& actor, const std::string& name, std::uint64_t seed, int frames = 0,
                   Performance performance = Performance::exact);

// World position of the heel (0 left, 1 right) in a pose: where heel strikes are measured.
Eigen::Vector3d heel(const Actor& actor, const Pose& pose, int side);

} // namespace gv::synth
