#include "tools/gv-blend/blend.h"

#include "formats/geometry_video.h"
#include "formats/rig.h"
#include "libshared/atomic_output.h"
#include "libshared/error.h"
#include "libshared/floor_frame.h"
#include "libshared/progress.h"
#include "libshared/root_placement.h"
#include "libshared/stats.h"
#include "tools/gv-blend/seam.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace gv::blend {

namespace fs = std::filesystem;

namespace {

// A clip in the floor frame (z the height above the floor): each frame with its root's placement taken
// out, so that frames of clips filmed in different places, or a cycle apart, can be compared and mixed,
// and the roots (x, y on the floor, z the root's height).
struct Clip {
  std::string path;
  std::vector<GeometryImage> local;
  std::vector<RootPose> root;
  int first = 0; // the frame of the video that local[0] is
};

RootPose root_of(const Eigen::Isometry3d& pose, double height) {
  RootPose r;
  r.position = Eigen::Vector3d(pose.translation().x(), pose.translation().y(), height);
  r.heading = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
  return r;
}

RootPose mix(const RootPose& a, const RootPose& b, double w) {
  RootPose r;
  r.position = (1 - w) * a.position + w * b.position;
  r.heading = a.heading + w * std::remainder(b.heading - a.heading, 2 * M_PI);
  return r;
}

Eigen::Isometry3d power(const Eigen::Isometry3d& t, long q) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d step = q < 0 ? t.inverse() : t;
  for (long k = 0; k < std::abs(q); ++k) out = out * step;
  return out;
}

// Where the player puts the frame after the last of `root`: the last step repeated (root_placement.h).
Eigen::Isometry3d pose_after(const std::vector<RootPose>& root) {
  return floor_pose(root.back()) * step_after(root, static_cast<int>(root.size()) - 1);
}

// Frame k of a cyclic clip played round and round, k any integer: its frame k mod L and the placement the
// player gives it, each lap moved on by the cycle's own displacement.
struct Lap {
  int frame;
  Eigen::Isometry3d pose;
};

Lap lap(const Clip& c, long k) {
  const long L = static_cast<long>(c.root.size());
  const long q = k >= 0 ? k / L : -((-k + L - 1) / L);
  const int r = static_cast<int>(k - q * L);
  const Eigen::Isometry3d cycle = pose_after(c.root) * floor_pose(c.root.front()).inverse();
  return {r, power(cycle, q) * floor_pose(c.root[static_cast<std::size_t>(r)])};
}

// Frames first..last of a video, each in its root's frame.
Clip load(const std::string& path, const MotionClip& entry, int first, int last, const FloorFrame& floor) {
  GeometryVideoReader reader(path); // blend_graph has checked its length against the graph
  Clip c;
  c.path = path;
  c.first = first;
  GeometryImage image;
  for (int f = 0; f <= last; ++f) {
    if (!reader.read(image)) throw Error(path, "ends at frame " + std::to_string(f));
    if (f < first) continue;
    RootPose r = entry.root[static_cast<std::size_t>(f)];
    r.position = floor.to_floor(r.position);
    const Eigen::Isometry3d to_local = floor_pose(r).inverse();
    const Eigen::Matrix3d turn = to_local.linear() * floor.rotation;
    for (auto& p : image.position) p = (to_local * floor.to_floor(p.cast<double>())).cast<float>();
    for (auto& n : image.normal) n = (turn * n.cast<double>()).cast<float>();
    c.local.push_back(std::move(image));
    c.root.push_back(r);
    image = GeometryImage{};
  }
  return c;
}

// Writes the clip to `path`; errors name `name`, where the file goes once the folder is in place.
void write(const Clip& c, const std::string& path, const std::string& name, const GeometryVideoHeader& like,
           const FloorFrame& floor) try {
  std::vector<GeometryImage> frames(c.local.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Eigen::Isometry3d placed = floor_pose(c.root[f]);
    frames[f].size = c.local[f].size;
    frames[f].units = c.local[f].units;
    frames[f].colour = c.local[f].colour;
    frames[f].position.reserve(c.local[f].position.size());
    for (const auto& p : c.local[f].position) {
      const Eigen::Vector3d q = floor.to_rig(placed * p.cast<double>());
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      frames[f].position.push_back(q.cast<float>());
    }
  }
  GeometryVideoHeader header = geometry_video_quantisation(lo, hi, like.bits == 8, path);
  header.size = like.size;
  header.level = like.level;
  header.fps = like.fps;
  header.frames = static_cast<int>(frames.size());
  header.units = like.units;
  header.colour = like.colour;
  GeometryVideoWriter writer(path, header);
  for (std::size_t f = 0; f < frames.size(); ++f) writer.add(frames[f], path + " frame " + std::to_string(f));
  writer.finish();
} catch (const Error& e) {
  throw Error(name, e.reason());
}

// One frame to blend: out[index] becomes (1 − w)·target + w·source, the source's root placed at
// `source_root` in the target's clip.
struct Pair {
  Clip* out;
  int index;
  const GeometryImage* target;
  std::string target_name;
  const GeometryImage* source;
  std::string source_name;
  RootPose source_root;
  double w;
};

std::string frame_name(const Clip& c, int f) { return c.path + " frame " + std::to_string(c.first + f); }

// Blends the pairs and returns what each match found, for --stats.
nlohmann::json blend_pairs(std::vector<Pair>& pairs, const BlendOptions& o) {
  Progress progress("blend", pairs.size());
  std::vector<GeometryImage> blended(pairs.size());
  nlohmann::json matches = nlohmann::json::array();
  // The pairs one after another: each match is itself spread over the threads.
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Pair& p = pairs[i];
    match::MatchReport report;
    blended[i] = blend_frames(*p.target, p.target_name, *p.source, p.source_name, p.w, o.method, o.match, &report);
    if (o.method == Method::match)
      matches.push_back({{"frame", p.index}, {"source", p.source_name}, {"weight", p.w}, {"energy", report.energy},
                         {"flips", report.flips}});
    progress.step();
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    Pair& p = pairs[i];
    RootPose& r = p.out->root[static_cast<std::size_t>(p.index)];
    r = mix(r, p.source_root, p.w);
    p.out->local[static_cast<std::size_t>(p.index)] = std::move(blended[i]);
  }
  return matches;
}

int wrap(int f, int L) { return ((f % L) + L) % L; }

// How far from seamless a hard cut from frame f of `a` to frame g of `b` is: the change between the two as
// the player shows them, over the clips' own median change around it (up to 4 frame pairs on each side).
double cut_ratio(const Clip& a, int f, const Clip& b, int g) {
  auto step = [](const Clip& c, int k) {
    return surface_change(c.local[static_cast<std::size_t>(k)], c.local[static_cast<std::size_t>(k) + 1], step_after(c.root, k));
  };
  std::vector<double> around;
  for (int k = std::max(0, f - 4); k < f; ++k) around.push_back(step(a, k));
  for (int k = g; k < std::min(static_cast<int>(b.local.size()) - 1, g + 4); ++k) around.push_back(step(b, k));
  if (around.empty()) return 1;
  std::nth_element(around.begin(), around.begin() + static_cast<std::ptrdiff_t>(around.size() / 2), around.end());
  const double motion = around[around.size() / 2];
  const double cut = surface_change(a.local[static_cast<std::size_t>(f)], b.local[static_cast<std::size_t>(g)], step_after(a.root, f));
  return motion > 0 ? cut / motion : 1;
}

// --blend-frames auto (Wang & Bodenheimer 2004: the farther apart the poses, the longer the blend): a cut
// `ratio` times the clips' own motion, blended linearly over n frames, spreads its excess over n + 1
// steps, each then about 1 + (ratio − 1)/(n + 1) times the motion; n is the fewest frames that keep that
// within 1.1, at least 2 and at most 25.
int auto_length(double ratio) {
  return std::clamp(static_cast<int>(std::ceil((ratio - 1) / 0.1)) - 1, 2, 25);
}

std::vector<int> reindexed(const std::vector<int>& frames, int start, int L) {
  std::vector<int> out;
  for (int f : frames) out.push_back(wrap(f - start, L));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace

double blend_weight(int j, int n, Ease ease) {
  const double t = (j + 1.0) / (n + 1.0);
  return ease == Ease::smooth ? t * t * (3 - 2 * t) : t;
}

MotionGraph blend_graph(const BlendOptions& o) {
  if (o.blend_frames < 0 || o.blend_frames > 50) throw UsageError("--blend-frames must be auto or between 1 and 50");
  const MotionGraph graph = read_motion_graph(o.input);
  FloorFrame floor;
  if (!o.rig.empty()) {
    const Rig rig = read_rig(o.rig);
    floor = FloorFrame::from_rig(rig.up, rig.floor);
  }
  const fs::path in_base = fs::path(o.input).parent_path(); // so that errors name the videos as the user would
  const fs::path out_json = fs::absolute(o.output).lexically_normal();
  const fs::path out_dir = out_json.parent_path() / out_json.stem();
  auto video_of = [&](const MotionClip& c) { return (in_base / c.video).lexically_normal().string(); };

  // Every video one size and rate, as the graph says.
  std::map<std::string, GeometryVideoHeader> headers;
  std::string first_path;
  for (const auto* list : {&graph.clips, &graph.transitions})
    for (const MotionClip& c : *list) {
      const std::string path = video_of(c);
      GeometryVideoHeader h = read_geometry_video_header(path);
      if (first_path.empty()) first_path = path;
      const GeometryVideoHeader& first = headers.empty() ? h : headers.begin()->second;
      if (h.size != first.size)
        throw Error(path, std::to_string(h.size) + "² frames, not " + std::to_string(first.size) + "² as " + first_path);
      if (h.fps != first.fps) throw Error(path, "another frame rate than " + first_path);
      if (h.frames != c.frames)
        throw Error(path, std::to_string(h.frames) + " frames, but the graph gives " + c.name + " " + std::to_string(c.frames));
      headers[c.name] = h;
    }
  AtomicFolder videos(out_dir);

  // The frames each join blends: none for a cut, --blend-frames, or (auto) as many as its cut needs.
  auto frames_for = [&](const Clip& a, int f, const Clip& b, int g) {
    if (o.method == Method::cut) return 0;
    return o.blend_frames > 0 ? o.blend_frames : auto_length(cut_ratio(a, f, b, g));
  };
  MotionGraph out;
  out.fps = graph.fps;
  std::map<std::string, Clip> cycles;
  std::map<std::string, int> cycle_start;
  auto entry_for = [&](const MotionClip& c, const Clip& made) {
    MotionClip e = c;
    const fs::path video = out_dir / (c.name + ".avi");
    e.video = video.lexically_relative(out_json.parent_path()).generic_string();
    e.frames = static_cast<int>(made.local.size());
    e.root.clear();
    for (const RootPose& r : made.root) e.root.push_back({floor.to_rig(r.position), r.heading});
    write(made, (videos.temp_path() / video.filename()).string(), video.lexically_relative(fs::current_path()).string(),
          headers.at(c.name), floor);
    return e;
  };

  // Cycles: frames start..end, the loop from end back to start blended.
  for (const MotionClip& c : graph.clips) {
    const std::string path = video_of(c);
    const bool has_cycle = c.cyclic && c.measured.cycle_start >= 0;
    const int s = has_cycle ? c.measured.cycle_start : 0, e = has_cycle ? c.measured.cycle_end : c.frames - 1;
    const int L = e - s + 1;
    // The paper blends the last frames with those before the start; a clip that starts on its cycle has
    // only the frames after its end to give.
    const int limit = o.blend_frames > 0 ? o.blend_frames : 25;
    const int before = c.cyclic ? std::min(limit, s) : 0, after = c.cyclic ? std::min(limit, c.frames - 1 - e) : 0;
    const bool use_before = before >= after;
    Clip whole = load(path, c, use_before ? s - before : s, use_before ? e : e + after, floor);
    Clip cycle;
    cycle.path = path;
    cycle.first = s;
    const int offset = s - whole.first;
    cycle.local.assign(whole.local.begin() + offset, whole.local.begin() + offset + L);
    cycle.root.assign(whole.root.begin() + offset, whole.root.begin() + offset + L);
    const int k = std::min({use_before ? before : after, L / 2, c.cyclic ? frames_for(cycle, L - 1, cycle, 0) : 0});
    // One lap of the cycle: the placement that takes frame start to where the frame after end goes.
    const Eigen::Isometry3d one_lap = pose_after(cycle.root) * floor_pose(cycle.root.front()).inverse();
    std::vector<Pair> pairs;
    for (int j = 0; j < k; ++j) {
      const int t = use_before ? L - k + j : j;          // the frame of the cycle blended
      const int f = use_before ? offset - k + j : offset + L + j; // the frame a lap before (after) it
      const RootPose& sr = whole.root[static_cast<std::size_t>(f)];
      const Eigen::Isometry3d placed = (use_before ? one_lap : one_lap.inverse()) * floor_pose(sr);
      const double w = use_before ? blend_weight(j, k, o.ease) : 1 - blend_weight(j, k, o.ease);
      pairs.push_back({&cycle, t, &cycle.local[static_cast<std::size_t>(t)], frame_name(cycle, t),
                       &whole.local[static_cast<std::size_t>(f)], frame_name(whole, f), root_of(placed, sr.position.z()), w});
    }
    const nlohmann::json matches = blend_pairs(pairs, o);
    stats()["blend"][c.name] = {{"frames", L}, {"cycle", {s, e}}, {"blended", k}, {"blended_with", use_before ? "before" : "after"},
                                {"matches", matches}};
    MotionClip made = entry_for(c, cycle);
    made.leave = reindexed(c.leave, s, L);
    made.enter = reindexed(c.enter, s, L);
    if (made.measured.present && has_cycle) {
      for (auto& strikes : made.measured.heel_strikes) {
        std::vector<int> kept;
        for (int f : strikes)
          if (f >= s && f <= e) kept.push_back(f - s);
        strikes = kept;
      }
      made.measured.cycle_start = 0;
      made.measured.cycle_end = L - 1;
    }
    out.clips.push_back(made);
    cycle_start[c.name] = s;
    cycles.emplace(c.name, std::move(cycle));
  }

  // Transitions: the first frames blended with the clip left, the last with the clip entered.
  for (std::size_t i = 0; i < graph.transitions.size(); ++i) {
    const MotionClip& t = graph.transitions[i];
    const std::string path = video_of(t);
    const std::string field = "transitions[" + std::to_string(i) + "]";
    if (t.leave.size() != 1 || t.enter.size() != 1)
      throw Error(o.input, field + ": gv-blend blends a transition at one leave and one enter frame");
    auto cyclic = [&](const std::string& name) -> const Clip& {
      auto found = cycles.find(name);
      const MotionClip* c = graph.clip(name);
      if (found == cycles.end() || !c || !c->cyclic)
        throw Error(o.input, field + ": " + name + " is not a cyclic clip, so there is nothing to blend its ends with");
      return found->second;
    };
    const Clip &A = cyclic(t.from), &B = cyclic(t.to);
    const int a = wrap(t.leave[0] - cycle_start[t.from], static_cast<int>(A.root.size()));
    const int b = wrap(t.enter[0] - cycle_start[t.to], static_cast<int>(B.root.size()));
    Clip X = load(path, t, 0, t.frames - 1, floor);
    const int m = t.frames;
    std::vector<Pair> pairs;
    // A[a + 1] is where X[0] plays; X's frames from 0 on are blended with A's from a + 1 on.
    const Eigen::Isometry3d into_x = floor_pose(X.root.front()) * lap(A, a + 1).pose.inverse();
    const int k_in = std::min(m / 2, frames_for(A, a, X, 0));
    for (int j = 0, k = k_in; j < k; ++j) {
      const Lap l = lap(A, a + 1 + j);
      pairs.push_back({&X, j, &X.local[static_cast<std::size_t>(j)], frame_name(X, j), &A.local[static_cast<std::size_t>(l.frame)],
                       frame_name(A, l.frame), root_of(into_x * l.pose, A.root[static_cast<std::size_t>(l.frame)].position.z()),
                       1 - blend_weight(j, k, o.ease)});
    }
    // B[b] plays after X's last frame, where X[m] would; X's last frames are blended with B's before b.
    const Eigen::Isometry3d from_b = pose_after(X.root) * lap(B, b).pose.inverse();
    const int k_out = std::min(m / 2, frames_for(X, m - 1, B, b));
    for (int j = 0, k = k_out; j < k; ++j) {
      const Lap l = lap(B, b - k + j);
      const int x = m - k + j;
      pairs.push_back({&X, x, &X.local[static_cast<std::size_t>(x)], frame_name(X, x), &B.local[static_cast<std::size_t>(l.frame)],
                       frame_name(B, l.frame), root_of(from_b * l.pose, B.root[static_cast<std::size_t>(l.frame)].position.z()),
                       blend_weight(j, k, o.ease)});
    }
    const nlohmann::json matches = blend_pairs(pairs, o);
    stats()["blend"][t.name] = {{"frames", m}, {"blended", {k_in, k_out}}, {"matches", matches}};
    MotionClip made = entry_for(t, X);
    made.leave = {a};
    made.enter = {b};
    out.transitions.push_back(made);
  }
  // The graph is written whole before the videos' folder goes into place, and goes in right after it.
  const fs::path staged = videos.temp_path() / out_json.filename();
  write_motion_graph(out, staged.string());
  AtomicOutput graph_file(o.output);
  std::error_code ec;
  fs::rename(staged, graph_file.temp_path(), ec);
  if (ec) throw Error(o.output, "cannot write: " + ec.message());
  videos.commit();
  graph_file.commit();
  return out;
}

} // namespace gv::blend
