#pragma once
// Playback of a motion graph (the paper's §5.2), one graph frame per step, with no OpenGL: which clip or
// transition shows which frame, and where the character stands. A graph starts in its first cyclic
// clip; a requested state is reached through the graph's transitions (shortest route, file order on
// ties), a clip being left only at a frame its transition lists, so the motion never jumps.
//
// Leaving clip A after showing frame a starts the transition at its frame 0; a transition's last frame
// is followed by its `to` clip at enter[0]. At each switch (and at a cyclic clip's wrap) the placement of
// clip coordinates in the world is updated so that the root continues by A's own last step: the floor
// position and heading of the new frame are where A's next frame would have been.
#include "formats/motion_graph.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace gv {

class GraphPlayback {
public:
  explicit GraphPlayback(const MotionGraph& graph);

  // Asks for a clip by name; false (and nothing changes) when there is no such clip or no route to it.
  bool request(const std::string& clip);
  // Turns the walking direction about the up axis through the root, now if in a cyclic clip, else as
  // soon as one is reached.
  void turn(double radians);
  // Shows the next frame.
  void step();

  // Index into segments(): clips first, then transitions, in file order.
  int segment() const { return segment_; }
  int frame() const { return frame_; }
  const MotionClip& current() const { return *segments_[segment_]; }
  const std::vector<const MotionClip*>& segments() const { return segments_; }
  const std::string& target() const { return segments_[target_]->name; }
  // Clip coordinates → world: a turn about z and a shift on the floor.
  const Eigen::Isometry3d& placement() const { return placement_; }
  // The root of the frame shown, in the world (heading in radians).
  RootPose root() const;

private:
  // The transition that starts the shortest route from clip `from` to clip `to`, or −1.
  int route(int from, int to) const;
  void switch_to(int segment, int frame);

  std::vector<const MotionClip*> segments_;
  int clips_ = 0;
  int segment_ = 0, frame_ = 0, target_ = 0;
  int last_cyclic_ = 0;
  double pending_turn_ = 0;
  Eigen::Isometry3d placement_ = Eigen::Isometry3d::Identity();
};

// A --script: "FRAME:CLIP" and "FRAME:turn=DEGREES" entries separated by spaces, e.g.
// "0:idle 50:walk 80:turn=30 120:jog". Frames must not decrease.
struct ScriptEvent {
  int frame = 0;
  std::string clip; // empty for a turn
  double turn_degrees = 0;
};
// Throws gv::UsageError naming the bad entry, or a clip the graph does not have.
std::vector<ScriptEvent> parse_script(const std::string& script, const MotionGraph& graph);

} // namespace gv
