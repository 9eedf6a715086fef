#include "tools/gv-play/control.h"

#include "libshared/error.h"
#include "libshared/root_placement.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace gv {

namespace {

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

} // namespace

GraphPlayback::GraphPlayback(const MotionGraph& graph) {
  for (const auto& c : graph.clips) segments_.push_back(&c);
  for (const auto& t : graph.transitions) segments_.push_back(&t);
  clips_ = static_cast<int>(graph.clips.size());
  if (clips_ == 0) throw Error("", "the graph has no clips");
  auto first = std::find_if(graph.clips.begin(), graph.clips.end(), [](const auto& c) { return c.cyclic; });
  segment_ = first == graph.clips.end() ? 0 : static_cast<int>(first - graph.clips.begin());
  target_ = last_cyclic_ = segment_;
}

int GraphPlayback::route(int from, int to) const {
  // Breadth-first over clips; first_hop[c] is the transition that starts the route to c.
  std::vector<int> first_hop(clips_, -1);
  std::vector<bool> seen(clips_, false);
  std::deque<int> queue{from};
  seen[from] = true;
  auto index = [&](const std::string& name) {
    for (int i = 0; i < clips_; ++i)
      if (segments_[i]->name == name) return i;
    return -1;
  };
  while (!queue.empty()) {
    int c = queue.front();
    queue.pop_front();
    for (int t = clips_; t < static_cast<int>(segments_.size()); ++t) {
      if (segments_[t]->from != segments_[c]->name) continue;
      int next = index(segments_[t]->to);
      if (next < 0 || seen[next]) continue;
      seen[next] = true;
      first_hop[next] = c == from ? t : first_hop[c];
      if (next == to) return first_hop[next];
      queue.push_back(next);
    }
  }
  return -1;
}

bool GraphPlayback::request(const std::string& clip) {
  for (int i = 0; i < clips_; ++i) {
    if (segments_[i]->name != clip) continue;
    // From inside a transition the route starts at the clip it arrives in.
    int from = segment_;
    if (segment_ >= clips_)
      for (int j = 0; j < clips_; ++j)
        if (segments_[j]->name == current().to) from = j;
    if (i != from && route(from, i) < 0) return false;
    target_ = i;
    return true;
  }
  return false;
}

void GraphPlayback::turn(double radians) {
  pending_turn_ += radians;
  if (segment_ < clips_ && current().cyclic) {
    Eigen::Vector3d p = current().root[frame_].position;
    Eigen::Vector3d pivot(p.x(), p.y(), 0);
    placement_ = placement_ * Eigen::Translation3d(pivot) *
                 Eigen::AngleAxisd(pending_turn_, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-pivot);
    pending_turn_ = 0;
  }
}

void GraphPlayback::switch_to(int segment, int frame) {
  const MotionClip& from = current();
  const MotionClip& to = *segments_[segment];
  placement_ = placement_ * floor_pose(from.root[frame_]) * step_after(from.root, frame_) *
               floor_pose(to.root[frame]).inverse();
  segment_ = segment;
  frame_ = frame;
  if (segment_ < clips_ && current().cyclic) {
    last_cyclic_ = segment_;
    if (pending_turn_ != 0) turn(0);
  }
}

void GraphPlayback::step() {
  const MotionClip& c = current();
  if (segment_ >= clips_) {
    if (frame_ + 1 < c.frames) {
      ++frame_;
      return;
    }
    for (int j = 0; j < clips_; ++j)
      if (segments_[j]->name == c.to) {
        switch_to(j, c.enter.front());
        // A one-shot move goes back to where it came from unless something else is asked for.
        if (!segments_[j]->cyclic && target_ == j) target_ = last_cyclic_;
        return;
      }
    return;
  }
  if (target_ != segment_) {
    int t = route(segment_, target_);
    if (t >= 0 && contains(segments_[t]->leave, frame_)) {
      switch_to(t, 0);
      return;
    }
  }
  if (frame_ + 1 < c.frames)
    ++frame_;
  else if (c.cyclic)
    switch_to(segment_, 0);
  else if (target_ == segment_)
    target_ = last_cyclic_; // a one-shot move that ended holds its last frame until a route leaves it
}

RootPose GraphPlayback::root() const {
  const RootPose& r = current().root[frame_];
  RootPose w;
  w.position = placement_ * r.position;
  Eigen::Vector3d forward = placement_.linear() * Eigen::Vector3d(std::cos(r.heading), std::sin(r.heading), 0);
  w.heading = std::atan2(forward.y(), forward.x());
  return w;
}

std::vector<ScriptEvent> parse_script(const std::string& script, const MotionGraph& graph) {
  std::vector<ScriptEvent> events;
  std::istringstream in(script);
  std::string entry;
  while (in >> entry) {
    auto bad = [&](const std::string& why) { return UsageError("--script: " + entry + ": " + why); };
    auto colon = entry.find(':');
    if (colon == std::string::npos || colon == 0) throw bad("expected FRAME:CLIP or FRAME:turn=DEGREES");
    ScriptEvent e;
    std::size_t used = 0;
    try {
      e.frame = std::stoi(entry.substr(0, colon), &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (used != colon || e.frame < 0) throw bad("the frame must be a number 0 or more");
    std::string what = entry.substr(colon + 1);
    if (what.rfind("turn=", 0) == 0) {
      try {
        e.turn_degrees = std::stod(what.substr(5), &used);
      } catch (const std::exception&) {
        used = std::string::npos;
      }
      if (used != what.size() - 5 || !std::isfinite(e.turn_degrees)) throw bad("the turn must be degrees");
    } else {
      if (!graph.clip(what)) throw bad("the graph has no clip '" + what + "'");
      e.clip = what;
    }
    if (!events.empty() && e.frame < events.back().frame) throw bad("frames must not decrease");
    events.push_back(e);
  }
  return events;
}

} // namespace gv
