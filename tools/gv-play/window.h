#pragma once
// gv-play's window: a GLFW window with an OpenGL 3.3 core context (hidden when headless), and what its
// keyboard and mouse ask of the player, gathered between frames.
#include "formats/motion_graph.h"
#include "tools/gv-play/renderer.h"
#include "tools/gv-play/view.h"

#include <string>
#include <vector>

struct GLFWwindow;

namespace gv {

// The keys (1 idle, 2 walk, 3 jog, k kick or the digit's clip; c the rig's cameras; f follow; space
// pause; , . step; + − speed; q or Esc quit) and the mouse (drag to orbit, right or middle drag to pan,
// scroll to zoom).
struct Input {
  Orbit orbit;
  bool follow = true, paused = false, quit = false;
  int camera = -1; // −1: the free orbit, else the rig's camera
  int step = 0;    // single video: frames to step while paused
  double speed = 1;
  std::vector<std::string> requests;
  bool dragging = false, panning = false;
  double mouse_x = 0, mouse_y = 0;
  const MotionGraph* graph = nullptr;
  int rig_cameras = 0;
};

class Window {
public:
  // gv::Error("", reason) when there is no display or no OpenGL 3.3 core context. Swaps wait for the
  // display's refresh only with `vsync`.
  Window(int width, int height, const std::string& title, bool visible, bool vsync);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // From now on the window's events go to `input`, which must outlive it.
  void listen(Input& input);
  bool closing() const;
  // How far the arrow keys turn the walk over dt seconds (radians, left positive).
  double turn(double dt) const;
  // Copies the renderer's frame into the window at the window's size and swaps it in.
  void show(Renderer& renderer);
  void poll();

private:
  GLFWwindow* handle_ = nullptr;
};

} // namespace gv
