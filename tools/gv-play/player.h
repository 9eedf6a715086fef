#pragma once
// gv-play's stage: loads a motion graph or one geometry video, checks everything it can before a window
// opens, then shows it in a GLFW window (OpenGL 3.3 core) under keyboard and mouse control, or renders
// a fixed number of frames headless for --script, --record, --screenshot and --bench.
#include <string>

namespace gv {

struct PlayOptions {
  std::string input;       // GRAPH.json or CLIP.avi
  std::string script;      // "0:idle 50:walk 80:turn=30 120:jog"
  int frames = 0;          // headless: how many frames to render (0: from the script, else one cycle)
  std::string record;      // OUT.avi
  std::string screenshot;  // DIR/%04d.png (every frame) or OUT.png (the last)
  std::string camera;      // cameras.yaml:NAME, render exactly through that camera
  std::string rig;         // cameras.yaml, for the c key
  int bench = 0;           // render this many frames with vsync off and print frames per second
  std::string lod = "auto"; // auto, or a level 0, 1, 2 (257², 129², 65²)
  int width = 720, height = 576;
  double distance = 0;     // the orbit camera's distance from the character at the start (0: by its size)
  double speed = 1;        // playback speed of a single video
  bool status = true;      // the on-screen status line
  bool floor = true;
  std::string trace;       // FILE or -: one line per frame shown (state, frame, root)
  bool dry_run = false;    // run the control for --frames frames without OpenGL (with --trace)
};

// Returns the exit status; throws gv::Error for bad input, gv::UsageError for bad usage.
int play(const PlayOptions& options);

} // namespace gv
