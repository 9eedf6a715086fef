#include "formats/motion_graph.h"

#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace gv {
namespace {

using json = nlohmann::ordered_json;

// Reads one JSON document's fields with errors that name the field as the file spells it.
class Fields {
public:
  Fields(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw Error(path_, field + ": " + reason);
  }

  const json& member(const json& object, const std::string& field, const std::string& key) const {
    auto it = object.find(key);
    if (it == object.end()) fail(join(field, key), "missing");
    return *it;
  }

  double number(const json& object, const std::string& field, const std::string& key) const {
    const json& v = member(object, field, key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(join(field, key), "expected a number");
    return v.get<double>();
  }

  int integer(const json& object, const std::string& field, const std::string& key) const {
    const json& v = member(object, field, key);
    if (!v.is_number_integer()) fail(join(field, key), "expected an integer");
    return v.get<int>();
  }

  std::string string(const json& object, const std::string& field, const std::string& key) const {
    const json& v = member(object, field, key);
    if (!v.is_string() || v.get<std::string>().empty()) fail(join(field, key), "expected a non-empty string");
    return v.get<std::string>();
  }

  std::vector<int> frames(const json& object, const std::string& field, const std::string& key,
                          int count) const {
    const json& v = member(object, field, key);
    std::string name = join(field, key);
    if (!v.is_array()) fail(name, "expected an array of frame numbers");
    std::vector<int> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      std::string item = name + "[" + std::to_string(i) + "]";
      if (!v[i].is_number_integer()) fail(item, "expected a frame number");
      int f = v[i].get<int>();
      if (f < 0 || f >= count) fail(item, "frame " + std::to_string(f) + " outside 0.." + std::to_string(count - 1));
      out.push_back(f);
    }
    return out;
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

private:
  std::string path_;
};

MotionMeasures parse_measures(const Fields& in, const json& j, const std::string& field, int frames) {
  MotionMeasures m;
  auto it = j.find("measured");
  if (it == j.end()) return m;
  const json& v = *it;
  const std::string name = Fields::join(field, "measured");
  if (!v.is_object()) in.fail(name, "expected an object");
  m.present = true;
  if (v.contains("heel_strikes")) {
    const json& s = v["heel_strikes"];
    std::string sname = Fields::join(name, "heel_strikes");
    if (!s.is_object()) in.fail(sname, "expected {\"left\": [...], \"right\": [...]}");
    m.heel_strikes[0] = in.frames(s, sname, "left", frames);
    m.heel_strikes[1] = in.frames(s, sname, "right", frames);
    m.has_strikes = true;
  }
  if (v.contains("cycle")) {
    std::vector<int> cycle = in.frames(v, name, "cycle", frames);
    if (cycle.size() != 2 || cycle[0] > cycle[1]) in.fail(Fields::join(name, "cycle"), "expected [start, end], start ≤ end");
    m.cycle_start = cycle[0];
    m.cycle_end = cycle[1];
  }
  for (auto [key, target] : {std::pair<const char*, double*>{"cycle_distance", &m.cycle_distance},
                             {"step_distance", &m.step_distance},
                             {"leave_distance", &m.leave_distance},
                             {"enter_distance", &m.enter_distance}})
    if (v.contains(key)) {
      *target = in.number(v, name, key);
      if (*target < 0) in.fail(Fields::join(name, key), "must not be negative");
    }
  return m;
}

json measures_json(const MotionMeasures& m) {
  json out = json::object();
  if (m.has_strikes) out["heel_strikes"] = {{"left", m.heel_strikes[0]}, {"right", m.heel_strikes[1]}};
  if (m.cycle_start >= 0) out["cycle"] = {m.cycle_start, m.cycle_end};
  for (auto [key, value] : {std::pair<const char*, double>{"cycle_distance", m.cycle_distance},
                            {"step_distance", m.step_distance},
                            {"leave_distance", m.leave_distance},
                            {"enter_distance", m.enter_distance}})
    if (value >= 0) out[key] = value;
  return out;
}

MotionClip parse_clip(const Fields& in, const json& j, const std::string& field, bool transition) {
  if (!j.is_object()) in.fail(field, "expected an object");
  MotionClip c;
  c.name = in.string(j, field, "name");
  c.video = in.string(j, field, "video");
  c.frames = in.integer(j, field, "frames");
  if (c.frames < 1) in.fail(Fields::join(field, "frames"), "must be at least 1");
  if (!transition) {
    const json& cyclic = in.member(j, field, "cyclic");
    if (!cyclic.is_boolean()) in.fail(Fields::join(field, "cyclic"), "expected true or false");
    c.cyclic = cyclic.get<bool>();
  }
  const json& root = in.member(j, field, "root");
  std::string root_field = Fields::join(field, "root");
  if (!root.is_array()) in.fail(root_field, "expected an array of [x, y, z, heading]");
  if (static_cast<int>(root.size()) != c.frames)
    in.fail(root_field, std::to_string(root.size()) + " poses for " + std::to_string(c.frames) + " frames");
  for (std::size_t f = 0; f < root.size(); ++f) {
    const json& p = root[f];
    std::string item = root_field + "[" + std::to_string(f) + "]";
    if (!p.is_array() || p.size() != 4) in.fail(item, "expected [x, y, z, heading]");
    for (const json& v : p)
      if (!v.is_number() || !std::isfinite(v.get<double>())) in.fail(item, "expected finite numbers");
    c.root.push_back({Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()),
                      p[3].get<double>()});
  }
  if (transition) {
    c.from = in.string(j, field, "from");
    c.to = in.string(j, field, "to");
  } else {
    c.leave = in.frames(j, field, "leave", c.frames);
    c.enter = in.frames(j, field, "enter", c.frames);
  }
  c.measured = parse_measures(in, j, field, c.frames);
  return c;
}

// A transition's leave/enter frames index its from/to clips, so they are checked once those are known.
void check_transition(const Fields& in, const json& j, const std::string& field, MotionClip& t,
                      const MotionGraph& graph) {
  const MotionClip* from = graph.clip(t.from);
  const MotionClip* to = graph.clip(t.to);
  if (!from) in.fail(Fields::join(field, "from"), "no clip named '" + t.from + "'");
  if (!to) in.fail(Fields::join(field, "to"), "no clip named '" + t.to + "'");
  t.leave = in.frames(j, field, "leave", from->frames);
  t.enter = in.frames(j, field, "enter", to->frames);
  if (t.leave.empty()) in.fail(Fields::join(field, "leave"), "a transition needs a frame to leave at");
  if (t.enter.empty()) in.fail(Fields::join(field, "enter"), "a transition needs a frame to enter at");
}

json root_json(const std::vector<RootPose>& root) {
  json out = json::array();
  for (const RootPose& p : root) out.push_back({p.position.x(), p.position.y(), p.position.z(), p.heading});
  return out;
}

} // namespace

const MotionClip* MotionGraph::clip(const std::string& name) const {
  for (const MotionClip& c : clips)
    if (c.name == name) return &c;
  return nullptr;
}

MotionGraph read_motion_graph(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path, "cannot open");
  std::stringstream text;
  text << file.rdbuf();
  if (text.str().empty()) throw Error(path, "empty file");
  json j = json::parse(text.str(), nullptr, false);
  if (j.is_discarded()) throw Error(path, "not JSON");
  Fields in(path);
  if (!j.is_object()) in.fail("(top level)", "expected an object");
  if (!j.contains("format") || j["format"] != "gv-motion-graph") in.fail("format", "expected \"gv-motion-graph\"");
  if (in.integer(j, "", "version") != 1) in.fail("version", "only version 1 is known");

  MotionGraph graph;
  if (j.contains("provenance")) {
    if (!j["provenance"].is_string()) in.fail("provenance", "expected a string");
    graph.provenance = j["provenance"].get<std::string>();
  }
  graph.fps = in.number(j, "", "fps");
  if (graph.fps <= 0) in.fail("fps", "must be positive");
  const json& clips = in.member(j, "", "clips");
  if (!clips.is_array() || clips.empty()) in.fail("clips", "expected a non-empty array");
  const json& transitions = in.member(j, "", "transitions");
  if (!transitions.is_array()) in.fail("transitions", "expected an array");

  std::set<std::string> names;
  auto unique = [&](const MotionClip& c, const std::string& field) {
    if (!names.insert(c.name).second) in.fail(field + ".name", "'" + c.name + "' is used twice");
  };
  for (std::size_t i = 0; i < clips.size(); ++i) {
    std::string field = "clips[" + std::to_string(i) + "]";
    graph.clips.push_back(parse_clip(in, clips[i], field, false));
    unique(graph.clips.back(), field);
  }
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    std::string field = "transitions[" + std::to_string(i) + "]";
    MotionClip t = parse_clip(in, transitions[i], field, true);
    unique(t, field);
    check_transition(in, transitions[i], field, t, graph);
    graph.transitions.push_back(std::move(t));
  }
  return graph;
}

void write_motion_graph(const MotionGraph& graph, const std::string& path) {
  json j;
  j["format"] = "gv-motion-graph";
  j["version"] = 1;
  j["provenance"] = provenance();
  j["fps"] = graph.fps;
  j["clips"] = json::array();
  for (const MotionClip& c : graph.clips) {
    j["clips"].push_back({{"name", c.name}, {"video", c.video}, {"frames", c.frames}, {"cyclic", c.cyclic},
                          {"leave", c.leave}, {"enter", c.enter}, {"root", root_json(c.root)}});
    if (c.measured.present) j["clips"].back()["measured"] = measures_json(c.measured);
  }
  j["transitions"] = json::array();
  for (const MotionClip& t : graph.transitions) {
    j["transitions"].push_back({{"name", t.name}, {"video", t.video}, {"frames", t.frames}, {"from", t.from},
                                {"to", t.to}, {"leave", t.leave}, {"enter", t.enter}, {"root", root_json(t.root)}});
    if (t.measured.present) j["transitions"].back()["measured"] = measures_json(t.measured);
  }
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path(), std::ios::binary);
    f << j.dump(1) << "\n";
    if (!f) throw Error(path, "cannot write");
  }
  out.commit();
}

} // namespace gv
