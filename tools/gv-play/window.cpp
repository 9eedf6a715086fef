#include "tools/gv-play/window.h"

#include "libshared/error.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gv {
namespace {

constexpr double turn_rate = std::numbers::pi / 2; // radians per second while an arrow key is held

std::string glfw_message;
void on_glfw_error(int, const char* message) { glfw_message = message; }

// The clip a key asks for: 1 idle, 2 walk, 3 jog, k kick when the graph has them, else digit i the i-th.
std::string clip_for_key(int key, const MotionGraph& graph) {
  static const std::pair<int, const char*> named[] = {
      {GLFW_KEY_1, "idle"}, {GLFW_KEY_2, "walk"}, {GLFW_KEY_3, "jog"}, {GLFW_KEY_K, "kick"}};
  for (const auto& [k, name] : named)
    if (k == key && graph.clip(name)) return name;
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
    std::size_t i = static_cast<std::size_t>(key - GLFW_KEY_1);
    if (i < graph.clips.size()) return graph.clips[i].name;
  }
  return "";
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  switch (key) {
  case GLFW_KEY_ESCAPE:
  case GLFW_KEY_Q: in.quit = true; return;
  case GLFW_KEY_F: in.follow = !in.follow; return;
  case GLFW_KEY_C: in.camera = in.rig_cameras == 0 ? -1 : (in.camera + 2) % (in.rig_cameras + 1) - 1; return;
  case GLFW_KEY_SPACE: in.paused = !in.paused; return;
  case GLFW_KEY_PERIOD: ++in.step; return;
  case GLFW_KEY_COMMA: --in.step; return;
  case GLFW_KEY_EQUAL:
  case GLFW_KEY_KP_ADD: in.speed = std::min(in.speed * 2, 16.0); return;
  case GLFW_KEY_MINUS:
  case GLFW_KEY_KP_SUBTRACT: in.speed = std::max(in.speed / 2, 1.0 / 16); return;
  default: break;
  }
  std::string clip = clip_for_key(key, *in.graph);
  if (!clip.empty()) in.requests.push_back(clip);
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
  auto& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  glfwGetCursorPos(window, &in.mouse_x, &in.mouse_y);
  if (button == GLFW_MOUSE_BUTTON_LEFT) in.dragging = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) in.panning = action == GLFW_PRESS;
}

void on_cursor(GLFWwindow* window, double x, double y) {
  auto& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  double dx = x - in.mouse_x, dy = y - in.mouse_y;
  in.mouse_x = x;
  in.mouse_y = y;
  if (in.dragging) {
    in.orbit.azimuth -= 0.008 * dx;
    in.orbit.elevation = std::clamp(in.orbit.elevation + 0.008 * dy, -0.2, 1.5);
    in.camera = -1;
  } else if (in.panning) {
    double scale = 0.0015 * in.orbit.distance;
    Eigen::Vector3d right(-std::sin(in.orbit.azimuth), std::cos(in.orbit.azimuth), 0);
    in.orbit.target += scale * (-dx * right + dy * Eigen::Vector3d::UnitZ());
    in.follow = false;
    in.camera = -1;
  }
}

void on_scroll(GLFWwindow* window, double, double dy) {
  auto& in = *static_cast<Input*>(glfwGetWindowUserPointer(window));
  in.orbit.distance = std::clamp(in.orbit.distance * std::pow(0.9, dy), 0.5, 50.0);
}

} // namespace

Window::Window(int width, int height, const std::string& title, bool visible, bool vsync) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) throw Error("", "no display for OpenGL (" + glfw_message + ")");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  handle_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!handle_) {
    glfwTerminate();
    throw Error("", "no OpenGL 3.3 core context (" + glfw_message + ")");
  }
  glfwMakeContextCurrent(handle_);
  if (epoxy_gl_version() < 33) {
    glfwDestroyWindow(handle_);
    glfwTerminate();
    throw Error("", "no OpenGL 3.3 core context");
  }
  glfwSwapInterval(vsync ? 1 : 0);
}

Window::~Window() {
  glfwDestroyWindow(handle_);
#if defined(__SANITIZE_ADDRESS__)
  // glfwTerminate closes the display, and Mesa unloads its driver, whose static data held the only
  // pointers to some of its own allocations: LeakSanitizer's check at exit would take those for leaks
  // and could not even name the library. Checking here, with the driver still loaded, finds every leak
  // of ours and none of those (the check runs once; the one at exit is then skipped).
  __lsan_do_leak_check();
#endif
  glfwTerminate();
}

void Window::listen(Input& input) {
  glfwSetWindowUserPointer(handle_, &input);
  glfwSetKeyCallback(handle_, on_key);
  glfwSetMouseButtonCallback(handle_, on_mouse_button);
  glfwSetCursorPosCallback(handle_, on_cursor);
  glfwSetScrollCallback(handle_, on_scroll);
}

bool Window::closing() const { return glfwWindowShouldClose(handle_); }

double Window::turn(double dt) const {
  double turn = 0;
  if (glfwGetKey(handle_, GLFW_KEY_LEFT) == GLFW_PRESS) turn += turn_rate * dt;
  if (glfwGetKey(handle_, GLFW_KEY_RIGHT) == GLFW_PRESS) turn -= turn_rate * dt;
  return turn;
}

void Window::show(Renderer& renderer) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(handle_, &width, &height);
  renderer.present(width, height);
  glfwSwapBuffers(handle_);
}

void Window::poll() { glfwPollEvents(); }

} // namespace gv
