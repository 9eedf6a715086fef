#pragma once
// The motion graph of a character (DESIGN.md §3): JSON with the frame rate, the clips (cyclic states
// such as idle, walk, jog, or one-shot moves such as a kick) and the transitions between them. Each has
// its geometry video (a path relative to the JSON file), its root motion per frame and the frames where
// it may be left or entered.
//
//   { "format": "gv-motion-graph", "version": 1, "provenance": "gv-graph 0.1.0 …", "fps": 25,
//     "clips": [ { "name": "walk", "video": "walk.avi", "frames": 25, "cyclic": true,
//                  "root": [[x, y, z, heading], ...],   // one per frame, clip coordinates, radians
//                  "leave": [0, 12], "enter": [0, 12] } ],
//     "transitions": [ { "name": "walk-jog", "video": "walk-jog.avi", "frames": 5, "from": "walk",
//                        "to": "jog", "leave": [12], "enter": [0], "root": [...] } ] }
//
// For a transition, "leave" holds the frame of `from` where the transition starts and "enter" the frame of
// `to` where it arrives.
//
// What gv-graph measured, for a person to check, rides along in an optional "measured" object per clip
// or transition (readers that do not know it pass it by; this one reads and round-trips it):
//   "measured": { "heel_strikes": {"left": [8], "right": [21]},   // frames of this clip
//                 "cycle": [0, 25], "cycle_distance": 0.004,      // clips: one whole cycle, its loop's distance
//                 "step_distance": 0.03,                          // the clip's median frame-to-frame distance
//                 "leave_distance": 0.02, "enter_distance": 0.03 } // transitions: the joins' distances
// Every field of it is optional; distances are gv-graph's shape-and-motion distance (0: alike).
#include <Eigen/Core>

#include <string>
#include <vector>

namespace gv {

struct RootPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double heading = 0; // about the rig's up axis, radians
};

// What gv-graph measured on a clip; absent fields are empty or negative.
struct MotionMeasures {
  bool present = false;                   // written only when true
  std::vector<int> heel_strikes[2];       // left, right; both absent when the clip was not searched
  bool has_strikes = false;
  int cycle_start = -1, cycle_end = -1;   // clips
  double cycle_distance = -1, step_distance = -1;
  double leave_distance = -1, enter_distance = -1; // transitions
};

struct MotionClip {
  std::string name;
  std::string video;
  int frames = 0;
  bool cyclic = false;          // clips only: the last frame flows into the first
  std::vector<RootPose> root;   // one per frame
  std::vector<int> leave;       // frames (of this clip, or of `from` for a transition) to leave at
  std::vector<int> enter;       // frames (of this clip, or of `to` for a transition) to enter at
  std::string from, to;         // transitions only
  MotionMeasures measured;
};

struct MotionGraph {
  double fps = 25;
  std::string provenance;  // what made the file ("provenance", optional); the writer writes its run's
  std::vector<MotionClip> clips;
  std::vector<MotionClip> transitions;
  // The clip with this name, or nullptr.
  const MotionClip* clip(const std::string& name) const;
};

// Reads and checks a graph: the JSON must parse and every field must be present, of the right type and
// consistent (unique names, one root pose per frame, frames in range, transitions between known clips).
// A problem throws gv::Error(path, "FIELD: reason"), FIELD spelled as in the file (clips[1].root[3]).
MotionGraph read_motion_graph(const std::string& path);
// Writes atomically, byte-stable for the same graph.
void write_motion_graph(const MotionGraph& graph, const std::string& path);

} // namespace gv
