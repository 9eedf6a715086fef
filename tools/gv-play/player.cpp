#include "tools/gv-play/player.h"

#include "formats/png.h"

#include "formats/rig.h"
#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "tools/gv-play/content.h"
#include "tools/gv-play/control.h"
#include "tools/gv-play/recorder.h"
#include "tools/gv-play/renderer.h"
#include "tools/gv-play/view.h"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <opencv2/imgproc.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <regex>
#include <sstream>

namespace gv {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double turn_rate = pi / 2; // radians per second while an arrow key is held

std::string glfw_message;
void on_glfw_error(int, const char* message) { glfw_message = message; }

struct CameraChoice {
  Rig rig;
  int index = -1;
};

// "cameras.yaml:cam03"; the name is after the last colon.
CameraChoice parse_camera(const std::string& spec) {
  auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw UsageError("--camera " + spec + ": expected CAMERAS.yaml:NAME");
  CameraChoice c;
  std::string path = spec.substr(0, colon);
  c.rig = read_rig(path);
  c.index = c.rig.index(spec.substr(colon + 1), path);
  return c;
}

// DIR/%04d.png: one %d (with an optional zero-padded width) or none at all.
bool check_screenshot_pattern(const std::string& pattern) {
  static const std::regex one(R"([^%]*%0?[0-9]*d[^%]*)"), none(R"([^%]*)");
  if (std::regex_match(pattern, one)) return true;
  if (std::regex_match(pattern, none)) return false;
  throw UsageError("--screenshot " + pattern + ": expected one %d (DIR/%04d.png) or none");
}

void write_png(const std::vector<std::uint8_t>& rgb, int width, int height, const std::string& path) {
  cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data())), bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  AtomicOutput out(path);
  if (!gv::write_png(out.temp_path(), bgr)) throw Error(path, "cannot write");
  out.commit();
}

class Trace {
public:
  explicit Trace(const std::string& path) : path_(path) {
    if (!path.empty() && path != "-") output_.emplace(path);
  }
  void add(int index, const GraphPlayback& p) {
    if (path_.empty()) return;
    RootPose r = p.root();
    char line[256];
    std::snprintf(line, sizeof line, "%d %s %d %.4f %.4f %.2f\n", index, p.current().name.c_str(), p.frame(),
                  r.position.x() + 0.0, r.position.y() + 0.0, r.heading * 180 / pi + 0.0);
    text_ << line;
  }
  void finish() {
    if (path_.empty()) return;
    if (path_ == "-") {
      std::cout << text_.str() << std::flush;
      return;
    }
    std::ofstream f(output_->temp_path());
    f << text_.str();
    if (!f.flush()) throw Error(path_, "cannot write");
    f.close();
    output_->commit();
  }

private:
  std::string path_;
  std::optional<AtomicOutput> output_;
  std::ostringstream text_;
};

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

// Seconds of CPU time this process has used, every thread (llvmpipe's rasteriser threads too): on a
// loaded machine a steadier measure of the work per frame than the wall clock.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A character reconstructed in a rig's frame, in the player's z-up world: its root motion (headings
// stay: they are about the up axis) and its bounds. The geometry itself is moved by the model matrix.
void bring_into_world(PlayContent& content, const Eigen::Isometry3d& world) {
  for (auto* clips : {&content.graph.clips, &content.graph.transitions})
    for (MotionClip& c : *clips)
      for (RootPose& r : c.root) r.position = world * r.position;
  for (SegmentFrames& s : content.segments) {
    Eigen::AlignedBox3d box;
    for (int k = 0; k < 8; ++k) box.extend(world * s.bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
    s.bounds = box;
  }
}

struct Window {
  GLFWwindow* handle = nullptr;
  ~Window() {
    if (handle) glfwDestroyWindow(handle);
    glfwTerminate();
  }
};

} // namespace

int play(const PlayOptions& o) {
  std::optional<CameraChoice> camera;
  if (!o.camera.empty()) camera = parse_camera(o.camera);
  std::optional<Rig> rig;
  if (!o.rig.empty()) rig = read_rig(o.rig);
  else if (camera) rig = camera->rig;
  bool numbered_screenshots = !o.screenshot.empty() && check_screenshot_pattern(o.screenshot);

  auto load_start = std::chrono::steady_clock::now();
  PlayContent content = load_content(o.input);
  double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
  stats()["seconds"]["load"] = load_seconds;
  // The rig says which way is up and where the floor is (DESIGN.md §3); without one, gv's own z up.
  Eigen::Isometry3d world = rig ? world_from_rig(rig->up, rig->floor) : Eigen::Isometry3d::Identity();
  bring_into_world(content, world);
  std::vector<ScriptEvent> script = parse_script(o.script, content.graph);

  std::vector<int> levels = lod_levels(content.size);
  int fixed_lod = -1;
  if (o.lod != "auto") {
    std::size_t used = 0;
    try {
      fixed_lod = std::stoi(o.lod, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != o.lod.size() || fixed_lod < 0 || fixed_lod >= static_cast<int>(levels.size()))
      throw UsageError("--lod " + o.lod + ": expected auto or a level 0 to " + std::to_string(levels.size() - 1) +
                       " (these clips are " + std::to_string(content.size) + "²)");
  }

  int width = camera ? camera->rig.cameras[camera->index].width : o.width;
  int height = camera ? camera->rig.cameras[camera->index].height : o.height;
  bool headless = o.frames > 0 || o.bench > 0 || !o.record.empty() || !o.screenshot.empty() || o.dry_run;
  int frames = o.bench > 0 ? o.bench : o.frames;
  if (headless && frames == 0) {
    GraphPlayback start(content.graph);
    frames = std::max(script.empty() ? 0 : script.back().frame + 1, start.current().frames);
  }

  GraphPlayback playback(content.graph);
  Trace trace(o.trace);
  std::size_t next_event = 0;
  auto apply_script = [&](int index) {
    for (; next_event < script.size() && script[next_event].frame == index; ++next_event) {
      const ScriptEvent& e = script[next_event];
      if (!e.clip.empty()) {
        if (!playback.request(e.clip))
          warn("frame " + std::to_string(index) + ": no route from " + playback.current().name + " to " + e.clip);
      } else {
        playback.turn(e.turn_degrees * pi / 180);
      }
    }
  };

  if (o.dry_run) {
    for (int i = 0; i < frames; ++i) {
      apply_script(i);
      trace.add(i, playback);
      playback.step();
    }
    trace.finish();
    return 0;
  }

  glfwSetErrorCallback(on_glfw_error);
  Window window;
  if (!glfwInit()) throw Error("", "no display for OpenGL (" + glfw_message + ")");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, headless ? GLFW_FALSE : GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  window.handle = glfwCreateWindow(width, height, ("gv-play " + o.input).c_str(), nullptr, nullptr);
  if (!window.handle) throw Error("", "no OpenGL 3.3 core context (" + glfw_message + ")");
  glfwMakeContextCurrent(window.handle);
  if (epoxy_gl_version() < 33) throw Error("", "no OpenGL 3.3 core context");
  glfwSwapInterval(o.bench > 0 || headless ? 0 : 1);

  auto upload_start = std::chrono::steady_clock::now();
  Renderer renderer(content, width, height);
  glFinish();
  double upload_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - upload_start).count();
  stats()["seconds"]["upload"] = upload_seconds;
  stats()["texture_bytes"] = renderer.texture_bytes();

  Input input;
  input.graph = &content.graph;
  input.speed = o.speed;
  input.rig_cameras = rig ? static_cast<int>(rig->cameras.size()) : 0;
  // With both --rig and --camera, the c key cycles through --rig's cameras, starting at the named one.
  input.camera = !camera ? -1 : o.rig.empty() ? camera->index
                                              : rig->index(camera->rig.cameras[camera->index].name, o.rig);
  input.follow = !content.single_video;
  const Eigen::AlignedBox3d& bounds = content.segments[playback.segment()].bounds;
  input.orbit.target = playback.placement() * bounds.center();
  input.orbit.distance = o.distance > 0 ? o.distance : std::max(2.0, 2.2 * bounds.sizes().maxCoeff());
  glfwSetWindowUserPointer(window.handle, &input);
  glfwSetKeyCallback(window.handle, on_key);
  glfwSetMouseButtonCallback(window.handle, on_mouse_button);
  glfwSetCursorPosCallback(window.handle, on_cursor);
  glfwSetScrollCallback(window.handle, on_scroll);

  std::optional<Recorder> recorder;
  if (!o.record.empty()) recorder.emplace(o.record, width, height, content.graph.fps);

  double fps = 0, graph_clock = 0;
  auto last = std::chrono::steady_clock::now(), bench_start = last;
  double cpu_start = cpu_seconds();
  std::vector<int> lod_frames(levels.size(), 0);
  int counted = 0;
  auto fps_start = last;
  for (int index = 0; headless ? index < frames : !input.quit && !glfwWindowShouldClose(window.handle); ++index) {
    if (headless) apply_script(index);
    for (const auto& r : input.requests)
      if (!playback.request(r)) warn("no route from " + playback.current().name + " to " + r);
    input.requests.clear();

    const MotionClip& clip = playback.current();
    Eigen::Vector3d centre = playback.placement() * content.segments[playback.segment()].bounds.center();
    if (input.follow) input.orbit.target = centre;
    ViewMatrices view = input.camera >= 0 ? camera_view(rig->cameras[input.camera], 0.05, 200)
                                          : orbit_view(input.orbit, width, height, 0.05, 200);
    if (input.camera >= 0) view.view = view.view * world.inverse().matrix();
    Frame f;
    f.segment = playback.segment();
    f.frame = playback.frame();
    f.placement = playback.placement() * world;
    f.root = playback.root().position;
    f.view = view.view;
    f.projection = view.projection;
    f.floor = o.floor;
    if (fixed_lod >= 0) {
      f.lod = fixed_lod;
    } else {
      double depth = std::max(0.05, -(view.view * centre.homogeneous()).z());
      double pixels = content.segments[f.segment].bounds.sizes().z() * view.projection(1, 1) / depth * height / 2;
      f.lod = automatic_lod(levels, pixels);
    }
    ++lod_frames[f.lod];
    if (o.status) {
      char line[256];
      std::snprintf(line, sizeof line, "%s  frame %d/%d  %.1f fps  lod %d%s", clip.name.c_str(), playback.frame(),
                    clip.frames, fps, levels[f.lod], input.paused ? "  paused" : "");
      f.status = line;
    }
    renderer.draw(f);
    trace.add(index, playback);

    if (recorder || !o.screenshot.empty()) {
      std::vector<std::uint8_t> rgb = renderer.read_rgb();
      if (recorder) recorder->add(rgb);
      if (numbered_screenshots) {
        std::vector<char> name(o.screenshot.size() + 32);
        std::snprintf(name.data(), name.size(), o.screenshot.c_str(), index);
        write_png(rgb, width, height, name.data());
      } else if (!o.screenshot.empty() && index == frames - 1) {
        write_png(rgb, width, height, o.screenshot);
      }
    }
    // A benchmark's frame is shown like one on screen, copied into the (hidden) window and swapped:
    // the swap also ends the frame's work, which a software renderer otherwise lets pile up unbounded.
    if (!headless || o.bench > 0) {
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(window.handle, &fw, &fh);
      renderer.present(fw, fh);
      glfwSwapBuffers(window.handle);
    }
    if (!headless) glfwPollEvents();

    auto now = std::chrono::steady_clock::now();
    ++counted;
    if (double span = std::chrono::duration<double>(now - fps_start).count(); span >= 0.5) {
      fps = counted / span;
      counted = 0;
      fps_start = now;
    }
    // Headless, one graph frame per rendered frame; on screen, the graph's own clock.
    int advance = 1;
    if (!headless) {
      double dt = std::chrono::duration<double>(now - last).count();
      double turn = 0;
      if (glfwGetKey(window.handle, GLFW_KEY_LEFT) == GLFW_PRESS) turn += turn_rate * dt;
      if (glfwGetKey(window.handle, GLFW_KEY_RIGHT) == GLFW_PRESS) turn -= turn_rate * dt;
      if (turn != 0) playback.turn(turn);
      graph_clock += input.paused ? 0 : dt * content.graph.fps * (content.single_video ? input.speed : 1);
      advance = static_cast<int>(graph_clock);
      graph_clock -= advance;
      if (input.paused && content.single_video && input.step != 0) {
        // Stepping back in a single clip is stepping forward frames − 1 times round its loop.
        advance = ((input.step % clip.frames) + clip.frames) % clip.frames;
        input.step = 0;
      }
    }
    last = now;
    for (int i = 0; i < advance; ++i) playback.step();
  }
  glFinish();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - bench_start).count();
  double cpu = cpu_seconds() - cpu_start;
  if (recorder) recorder->finish();
  trace.finish();
  if (o.bench > 0) {
    stats()["bench"] = {{"frames", o.bench}, {"seconds", seconds}, {"fps", o.bench / seconds}, {"cpu_seconds", cpu},
                        {"width", width}, {"height", height}, {"size", content.size}};
    std::printf("frames %d\nseconds %.3f\nfps %.1f\ncpu_ms_per_frame %.2f\nload_seconds %.3f\nupload_seconds %.3f\ntexture_mib %.1f\n",
                o.bench, seconds, o.bench / seconds, 1000 * cpu / o.bench, load_seconds, upload_seconds,
                static_cast<double>(renderer.texture_bytes()) / (1 << 20));
    // How often each level was drawn: what --lod auto chose at this size.
    std::printf("lod_frames");
    for (std::size_t l = 0; l < levels.size(); ++l) std::printf(" %d:%d", levels[l], lod_frames[l]);
    std::printf("\n");
  }
  return 0;
}

} // namespace gv
