#include "tools/gv-graph/graph.h"

#include "formats/geometry_video.h"
#include "formats/rig.h"
#include "libshared/error.h"
#include "libshared/parallel_for.h"
#include "libshared/stats.h"
#include "tools/gv-graph/clip_samples.h"
#include "tools/gv-graph/cycle.h"
#include "tools/gv-graph/heel_strikes.h"
#include "tools/gv-graph/join.h"
#include "tools/gv-graph/root_motion.h"
#include "tools/gv-graph/shape_histogram.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace gv::graph {

namespace fs = std::filesystem;

namespace {

std::string fixed(double x, int digits = 3) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << x;
  return s.str();
}

struct Analysis {
  ClipSamples samples;
  std::vector<RootPose> root;
  ClipMotion motion;
  bool transition = false, one_shot = false;
  std::string from, to;
};

std::vector<FrameDescriptor> descriptors(const ClipSamples& clip, const std::vector<RootPose>& root) {
  std::vector<FrameDescriptor> out(clip.frames.size());
  parallel_for(out.size(), [&](std::size_t f) {
    out[f].shape = shape_histogram(clip.frames[f], root[f]);
    out[f].velocity = root_velocity(root, static_cast<int>(f), clip.fps);
  });
  return out;
}

// Root motion, cycle and strikes of one clip. A cyclic clip's headings are averaged over its own cycle,
// found first with a second's average; another clip's over the cycles of the clips it goes between
// (`cycles`).
void analyse(Analysis& a, const GraphOptions& o, const std::vector<int>& cycles) {
  const ClipSamples& clip = a.samples;
  const int frames = static_cast<int>(clip.frames.size());
  const int min_length = std::max(4, static_cast<int>(std::lround(o.min_cycle * clip.fps)));
  const bool cyclic = !a.transition && !a.one_shot;
  if (cyclic && frames < min_length)
    throw Error(clip.path, std::to_string(frames) + " frames, too short for a cycle (at least " +
                               std::to_string(min_length) + " at " + fixed(clip.fps, 0) + " fps; --one-shot " +
                               clip.name + " if it is not cyclic)");
  const double height = body_height(clip);
  a.root = root_motion(clip, cyclic || cycles.empty() ? std::vector<int>{static_cast<int>(std::lround(clip.fps))} : cycles);
  a.motion.frames = descriptors(clip, a.root);
  if (cyclic) {
    Cycle c = find_cycle(a.motion.frames, min_length, o.window);
    a.root = root_motion(clip, {c.length()});
    a.motion.frames = descriptors(clip, a.root);
    c = find_cycle(a.motion.frames, min_length, o.window);
    if (c.distance > o.max_distance)
      throw Error(clip.path, "no cycle: the best loop, frames " + std::to_string(c.start) + " to " +
                                 std::to_string(c.end) + ", is " + fixed(c.distance) + " from seamless, more than " +
                                 "--max-distance " + fixed(o.max_distance) + " (--one-shot " + clip.name +
                                 " if it is not cyclic)");
    a.motion.cycle = c;
  }
  const Cycle& c = a.motion.cycle;
  a.motion.strikes = heel_strikes(foot_tracks(clip, a.root, height), c.start == 0 ? c.end : -1, height);
}

MotionClip graph_entry(const Analysis& a, const FloorFrame& floor, const fs::path& base) {
  MotionClip c;
  c.name = a.samples.name;
  fs::path video = fs::absolute(a.samples.path).lexically_normal();
  c.video = video.lexically_relative(base).generic_string();
  c.frames = static_cast<int>(a.samples.frames.size());
  for (const RootPose& r : a.root) c.root.push_back({floor.to_rig(r.position), r.heading});
  c.measured.present = c.measured.has_strikes = true;
  c.measured.heel_strikes[0] = a.motion.strikes[0];
  c.measured.heel_strikes[1] = a.motion.strikes[1];
  if (a.motion.cycle.start >= 0) {
    c.measured.cycle_start = a.motion.cycle.start;
    c.measured.cycle_end = a.motion.cycle.end;
    c.measured.cycle_distance = a.motion.cycle.distance;
    c.measured.step_distance = a.motion.cycle.step;
  }
  return c;
}

[[noreturn]] void too_far(const Analysis& t, const Analysis& clip, const Join& j, const char* what, double limit) {
  throw Error(t.samples.path, "no frame of " + clip.samples.path + " is alike enough to " + what + ": the nearest, frame " +
                                  std::to_string(j.nearest) + ", is " + fixed(j.distance) + " apart, more than " +
                                  fixed(limit) + " (its frame-to-frame step and --max-distance)");
}

} // namespace

std::vector<std::string> clip_paths(const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(in, ec))
        if (e.path().extension() == ".avi" && e.is_regular_file()) found.push_back(e.path().string());
      if (found.empty()) throw Error(in, "no geometry videos (*.avi) in this folder");
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else {
      out.push_back(in);
    }
  }
  return out;
}

MotionGraph build_motion_graph(const GraphOptions& o) {
  if (!(o.max_distance > 0)) throw UsageError("--max-distance must be positive");
  if (!(o.min_cycle > 0)) throw UsageError("--min-cycle must be positive");
  if (o.window < 0 || o.window > 25) throw UsageError("--window must be between 0 and 25");
  FloorFrame floor;
  if (!o.rig.empty()) {
    Rig rig = read_rig(o.rig);
    floor = FloorFrame::from_rig(rig.up, rig.floor);
  }
  std::vector<std::string> paths = clip_paths(o.inputs);

  // Every clip one size, one frame rate, one name.
  std::vector<Analysis> clips(paths.size());
  std::map<std::string, int> index;
  GeometryVideoHeader first;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    GeometryVideoHeader h = read_geometry_video_header(paths[i]);
    if (i == 0) first = h;
    if (h.size != first.size)
      throw Error(paths[i], std::to_string(h.size) + "² frames, not " + std::to_string(first.size) + "² as " + paths[0]);
    if (h.fps != first.fps)
      throw Error(paths[i], fixed(h.fps) + " fps, not " + fixed(first.fps) + " as " + paths[0]);
    std::string name = fs::path(paths[i]).stem().string();
    if (!index.emplace(name, static_cast<int>(i)).second)
      throw Error(paths[i], "a second clip named '" + name + "' (the first is " + paths[index[name]] + ")");
  }
  for (const std::string& name : o.one_shot)
    if (!index.count(name)) throw UsageError("--one-shot " + name + ": no clip of that name");
  for (std::size_t i = 0; i < paths.size(); ++i) {
    Analysis& a = clips[i];
    std::string name = fs::path(paths[i]).stem().string();
    a.one_shot = std::find(o.one_shot.begin(), o.one_shot.end(), name) != o.one_shot.end();
    auto dash = name.find('-');
    if (!a.one_shot && dash != std::string::npos && index.count(name.substr(0, dash)) &&
        index.count(name.substr(dash + 1))) {
      a.transition = true;
      a.from = name.substr(0, dash);
      a.to = name.substr(dash + 1);
    }
  }
  // The cyclic clips first: the others' headings are averaged over their cycles.
  std::vector<int> all_cycles;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (clips[i].transition || clips[i].one_shot) continue;
    clips[i].samples = read_clip_samples(paths[i], floor);
    analyse(clips[i], o, {});
    all_cycles.push_back(clips[i].motion.cycle.length());
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    Analysis& a = clips[i];
    if (!a.transition && !a.one_shot) continue;
    a.samples = read_clip_samples(paths[i], floor);
    std::vector<int> cycles = all_cycles;
    if (a.transition) {
      const Analysis &from = clips[index[a.from]], &to = clips[index[a.to]];
      if (from.transition || from.one_shot || to.transition || to.one_shot)
        throw Error(a.samples.path, "a transition must join two cyclic clips, and " + a.from + " or " + a.to + " is not one");
      cycles = {from.motion.cycle.length(), to.motion.cycle.length()};
    }
    analyse(a, o, cycles);
  }

  const fs::path base = fs::absolute(fs::path(o.output)).lexically_normal().parent_path();
  MotionGraph graph;
  graph.fps = first.fps;
  std::map<std::string, std::set<int>> leave, enter;
  for (const Analysis& a : clips) {
    if (a.transition || a.one_shot) continue;
    MotionClip c = graph_entry(a, floor, base);
    c.cyclic = true;
    graph.clips.push_back(c);
  }
  if (graph.clips.empty()) throw Error(paths.front(), "no cyclic clip among the inputs: a graph needs a state");
  for (const Analysis& a : clips) {
    if (!a.transition && !a.one_shot) continue;
    // A one-shot move leaves and returns to the cyclic clip whose frames are most like its ends.
    std::vector<std::pair<std::string, std::string>> ends;
    if (a.transition) {
      ends.emplace_back(a.from, a.to);
    } else {
      for (const MotionClip& c : graph.clips) ends.emplace_back(c.name, c.name);
    }
    double best = std::numeric_limits<double>::infinity();
    MotionClip t;
    Join best_leave, best_enter;
    std::string best_from, best_to;
    for (const auto& [from, to] : ends) {
      Join l = leave_for(clips[index[from]].motion, a.motion, o.window);
      Join e = enter_from(clips[index[to]].motion, a.motion, o.window);
      if (l.distance + e.distance < best) {
        best = l.distance + e.distance;
        best_leave = l, best_enter = e, best_from = from, best_to = to;
      }
    }
    // A join may be as far as the clip's own change from frame to frame (which holds the noise of a
    // reconstruction, frame by frame) and --max-distance more.
    const double leave_limit = o.max_distance + clips[index[best_from]].motion.cycle.step;
    const double enter_limit = o.max_distance + clips[index[best_to]].motion.cycle.step;
    if (best_leave.distance > leave_limit)
      too_far(a, clips[index[best_from]], best_leave, "lead into its first frame", leave_limit);
    if (best_enter.distance > enter_limit)
      too_far(a, clips[index[best_to]], best_enter, "follow its last frame", enter_limit);
    t = graph_entry(a, floor, base);
    t.from = best_from;
    t.to = best_to;
    t.leave = {best_leave.frame};
    t.enter = {best_enter.frame};
    t.measured.leave_distance = best_leave.distance;
    t.measured.enter_distance = best_enter.distance;
    leave[best_from].insert(best_leave.frame);
    enter[best_to].insert(best_enter.frame);
    graph.transitions.push_back(t);
  }
  for (MotionClip& c : graph.clips) {
    // A clip that nothing leaves or enters still needs a frame for each: its first.
    c.leave.assign(leave[c.name].begin(), leave[c.name].end());
    c.enter.assign(enter[c.name].begin(), enter[c.name].end());
    if (c.leave.empty()) c.leave = {c.measured.cycle_start};
    if (c.enter.empty()) c.enter = {c.measured.cycle_start};
  }
  stats()["clips"] = graph.clips.size();
  stats()["transitions"] = graph.transitions.size();
  return graph;
}

} // namespace gv::graph
