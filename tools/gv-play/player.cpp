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
#include "tools/gv-play/window.h"

#include <epoxy/gl.h>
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

// What play() settles before a window opens: the options read and checked against the content.
struct Session {
  std::optional<CameraChoice> camera;
  std::optional<Rig> rig;
  PlayContent content;
  double load_seconds = 0;
  Eigen::Isometry3d world = Eigen::Isometry3d::Identity(); // the rig's frame → the player's z-up world
  std::vector<ScriptEvent> script;
  std::vector<int> levels; // the sizes of the levels of detail
  int fixed_lod = -1;      // −1: --lod auto
  int width = 0, height = 0;
  bool headless = false;
  int frames = 0;          // headless: how many to render
  bool numbered_screenshots = false;
};

// --lod: auto (−1) or one of the content's levels.
int parse_lod(const std::string& lod, const std::vector<int>& levels, int size) {
  if (lod == "auto") return -1;
  int level = -1;
  std::size_t used = 0;
  try {
    level = std::stoi(lod, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != lod.size() || level < 0 || level >= static_cast<int>(levels.size()))
    throw UsageError("--lod " + lod + ": expected auto or a level 0 to " + std::to_string(levels.size() - 1) +
                     " (these clips are " + std::to_string(size) + "²)");
  return level;
}

Session prepare(const PlayOptions& o) {
  Session s;
  if (!o.camera.empty()) s.camera = parse_camera(o.camera);
  if (!o.rig.empty()) s.rig = read_rig(o.rig);
  else if (s.camera) s.rig = s.camera->rig;
  s.numbered_screenshots = !o.screenshot.empty() && check_screenshot_pattern(o.screenshot);

  auto load_start = std::chrono::steady_clock::now();
  s.content = load_content(o.input);
  s.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
  stats()["seconds"]["load"] = s.load_seconds;
  // The rig says which way is up and where the floor is (DESIGN.md §3); without one, gv's own z up.
  if (s.rig) s.world = world_from_rig(s.rig->up, s.rig->floor);
  bring_into_world(s.content, s.world);
  s.script = parse_script(o.script, s.content.graph);
  s.levels = lod_levels(s.content.size);
  s.fixed_lod = parse_lod(o.lod, s.levels, s.content.size);

  s.width = s.camera ? s.camera->rig.cameras[s.camera->index].width : o.width;
  s.height = s.camera ? s.camera->rig.cameras[s.camera->index].height : o.height;
  s.headless = o.frames > 0 || o.bench > 0 || !o.record.empty() || !o.screenshot.empty() || o.dry_run;
  s.frames = o.bench > 0 ? o.bench : o.frames;
  if (s.headless && s.frames == 0) {
    GraphPlayback start(s.content.graph);
    s.frames = std::max(s.script.empty() ? 0 : s.script.back().frame + 1, start.current().frames);
  }
  return s;
}

// The script's events, applied to the playback as their frames come.
class Script {
public:
  explicit Script(const std::vector<ScriptEvent>& events) : events_(events) {}
  void apply(int index, GraphPlayback& playback) {
    for (; next_ < events_.size() && events_[next_].frame == index; ++next_) {
      const ScriptEvent& e = events_[next_];
      if (!e.clip.empty()) {
        if (!playback.request(e.clip))
          warn("frame " + std::to_string(index) + ": no route from " + playback.current().name + " to " + e.clip);
      } else {
        playback.turn(e.turn_degrees * pi / 180);
      }
    }
  }

private:
  const std::vector<ScriptEvent>& events_;
  std::size_t next_ = 0;
};

// --dry-run: the control alone, frame by frame into the trace.
void dry_run(const Session& s, GraphPlayback& playback, Script& script, Trace& trace) {
  for (int i = 0; i < s.frames; ++i) {
    script.apply(i, playback);
    trace.add(i, playback);
    playback.step();
  }
  trace.finish();
}

// What the orbit camera looks at: the root on the ground, at the height of the clip's middle. Following
// the root, not the middle of the clip's bounds, keeps the camera still at a switch between clips (the
// bounds of two clips have different middles) and moving with the character within one.
Eigen::Vector3d orbit_target(const Session& s, const GraphPlayback& playback) {
  const Eigen::Vector3d root = playback.root().position;
  return {root.x(), root.y(), (playback.placement() * s.content.segments[playback.segment()].bounds.center()).z()};
}

// The input's state at the start: the orbit around the character, the c key's cameras.
Input start_input(const Session& s, const PlayOptions& o, const GraphPlayback& playback) {
  Input input;
  input.graph = &s.content.graph;
  input.speed = o.speed;
  input.rig_cameras = s.rig ? static_cast<int>(s.rig->cameras.size()) : 0;
  // With both --rig and --camera, the c key cycles through --rig's cameras, starting at the named one.
  input.camera = !s.camera ? -1
                 : o.rig.empty() ? s.camera->index
                                 : s.rig->index(s.camera->rig.cameras[s.camera->index].name, o.rig);
  input.follow = !s.content.single_video;
  const Eigen::AlignedBox3d& bounds = s.content.segments[playback.segment()].bounds;
  input.orbit.target = orbit_target(s, playback);
  input.orbit.distance = o.distance > 0 ? o.distance : std::max(2.0, 2.2 * bounds.sizes().maxCoeff());
  return input;
}

// What the renderer draws for the playback's frame, seen as the input asks; `fps` for the status line.
Frame compose_frame(const Session& s, const PlayOptions& o, const GraphPlayback& playback, Input& input, double fps) {
  const MotionClip& clip = playback.current();
  if (input.follow) input.orbit.target = orbit_target(s, playback);
  ViewMatrices view = input.camera >= 0 ? camera_view(s.rig->cameras[input.camera], 0.05, 200)
                                        : orbit_view(input.orbit, s.width, s.height, 0.05, 200);
  if (input.camera >= 0) view.view = view.view * s.world.inverse().matrix();
  Frame f;
  f.segment = playback.segment();
  f.frame = playback.frame();
  f.placement = playback.placement() * s.world;
  f.root = playback.root().position;
  f.view = view.view;
  f.projection = view.projection;
  f.floor = o.floor;
  if (s.fixed_lod >= 0) {
    f.lod = s.fixed_lod;
  } else {
    const Eigen::Vector3d centre = playback.placement() * s.content.segments[f.segment].bounds.center();
    double depth = std::max(0.05, -(view.view * centre.homogeneous()).z());
    double pixels = s.content.segments[f.segment].bounds.sizes().z() * view.projection(1, 1) / depth * s.height / 2;
    f.lod = automatic_lod(s.levels, pixels);
  }
  if (o.status) {
    char line[256];
    std::snprintf(line, sizeof line, "%s  frame %d/%d  %.1f fps  lod %d%s", clip.name.c_str(), playback.frame(),
                  clip.frames, fps, s.levels[f.lod], input.paused ? "  paused" : "");
    f.status = line;
  }
  return f;
}

// --record and --screenshot: frame `index` as the renderer drew it.
void save_frame(const Session& s, const PlayOptions& o, const Renderer& renderer, std::optional<Recorder>& recorder,
                int index) {
  if (!recorder && o.screenshot.empty()) return;
  std::vector<std::uint8_t> rgb = renderer.read_rgb();
  if (recorder) recorder->add(rgb);
  if (s.numbered_screenshots) {
    std::vector<char> name(o.screenshot.size() + 32);
    std::snprintf(name.data(), name.size(), o.screenshot.c_str(), index);
    write_png(rgb, s.width, s.height, name.data());
  } else if (!o.screenshot.empty() && index == s.frames - 1) {
    write_png(rgb, s.width, s.height, o.screenshot);
  }
}

// On screen, how many graph frames the time since the last frame is worth at the graph's frame rate (a
// single video at its speed), the arrow keys turning the walk meanwhile; headless, one a frame.
class GraphClock {
public:
  int advance(const Session& s, Window& window, GraphPlayback& playback, Input& input,
              std::chrono::steady_clock::time_point now) {
    int advance = 1;
    if (!s.headless) {
      double dt = std::chrono::duration<double>(now - last_).count();
      if (double turn = window.turn(dt); turn != 0) playback.turn(turn);
      clock_ += input.paused ? 0 : dt * s.content.graph.fps * (s.content.single_video ? input.speed : 1);
      advance = static_cast<int>(clock_);
      clock_ -= advance;
      const MotionClip& clip = playback.current();
      if (input.paused && s.content.single_video && input.step != 0) {
        // Stepping back in a single clip is stepping forward frames − 1 times round its loop.
        advance = ((input.step % clip.frames) + clip.frames) % clip.frames;
        input.step = 0;
      }
    }
    last_ = now;
    return advance;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  double clock_ = 0;
};

// Frames per second over the last half second or more, for the status line.
class FrameRate {
public:
  double update(std::chrono::steady_clock::time_point now) {
    ++counted_;
    if (double span = std::chrono::duration<double>(now - start_).count(); span >= 0.5) {
      fps_ = counted_ / span;
      counted_ = 0;
      start_ = now;
    }
    return fps_;
  }
  double fps() const { return fps_; }

private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  int counted_ = 0;
  double fps_ = 0;
};

struct BenchFigures {
  double seconds, cpu, upload_seconds;
  std::vector<int> lod_frames; // how often each level was drawn
};

void report_bench(const Session& s, const PlayOptions& o, const Renderer& renderer, const BenchFigures& b) {
  stats()["bench"] = {{"frames", o.bench}, {"seconds", b.seconds}, {"fps", o.bench / b.seconds},
                      {"cpu_seconds", b.cpu}, {"width", s.width}, {"height", s.height}, {"size", s.content.size}};
  std::printf("frames %d\nseconds %.3f\nfps %.1f\ncpu_ms_per_frame %.2f\nload_seconds %.3f\nupload_seconds %.3f\ntexture_mib %.1f\n",
              o.bench, b.seconds, o.bench / b.seconds, 1000 * b.cpu / o.bench, s.load_seconds, b.upload_seconds,
              static_cast<double>(renderer.texture_bytes()) / (1 << 20));
  // How often each level was drawn: what --lod auto chose at this size.
  std::printf("lod_frames");
  for (std::size_t l = 0; l < s.levels.size(); ++l) std::printf(" %d:%d", s.levels[l], b.lod_frames[l]);
  std::printf("\n");
}

} // namespace

int play(const PlayOptions& o) {
  Session s = prepare(o);
  GraphPlayback playback(s.content.graph);
  Script script(s.script);
  Trace trace(o.trace);
  if (o.dry_run) {
    dry_run(s, playback, script, trace);
    return 0;
  }

  Window window(s.width, s.height, "gv-play " + o.input, !s.headless, !(o.bench > 0 || s.headless));
  auto upload_start = std::chrono::steady_clock::now();
  Renderer renderer(s.content, s.width, s.height);
  glFinish();
  const double upload_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - upload_start).count();
  stats()["seconds"]["upload"] = upload_seconds;
  stats()["texture_bytes"] = renderer.texture_bytes();

  Input input = start_input(s, o, playback);
  window.listen(input);
  std::optional<Recorder> recorder;
  if (!o.record.empty()) recorder.emplace(o.record, s.width, s.height, s.content.graph.fps);

  GraphClock clock;
  FrameRate rate;
  const auto bench_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  std::vector<int> lod_frames(s.levels.size(), 0);
  for (int index = 0; s.headless ? index < s.frames : !input.quit && !window.closing(); ++index) {
    if (s.headless) script.apply(index, playback);
    for (const auto& r : input.requests)
      if (!playback.request(r)) warn("no route from " + playback.current().name + " to " + r);
    input.requests.clear();

    const Frame f = compose_frame(s, o, playback, input, rate.fps());
    ++lod_frames[f.lod];
    renderer.draw(f);
    trace.add(index, playback);
    save_frame(s, o, renderer, recorder, index);
    // A benchmark's frame is shown like one on screen, copied into the (hidden) window and swapped:
    // the swap also ends the frame's work, which a software renderer otherwise lets pile up unbounded.
    if (!s.headless || o.bench > 0) window.show(renderer);
    if (!s.headless) window.poll();

    const auto now = std::chrono::steady_clock::now();
    rate.update(now);
    for (int i = clock.advance(s, window, playback, input, now); i > 0; --i) playback.step();
  }
  glFinish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - bench_start).count();
  const double cpu = cpu_seconds() - cpu_start;
  if (recorder) recorder->finish();
  trace.finish();
  if (o.bench > 0) report_bench(s, o, renderer, {seconds, cpu, upload_seconds, lod_frames});
  return 0;
}

} // namespace gv
