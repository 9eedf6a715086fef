#include "tools/gv-synth/synth.h"

#include "formats/png.h"

#include "formats/capture.h"
#include "formats/mesh.h"
#include "formats/rig.h"
#include "libshared/context.h"
#include "libshared/atomic_output.h"
#include "libshared/error.h"
#include "libshared/parallel_for.h"
#include "libshared/progress.h"
#include "libshared/stats.h"
#include "tools/gv-synth/actor.h"
#include "tools/gv-synth/motion.h"
#include "tools/gv-synth/noise.h"
#include "tools/gv-synth/pose.h"
#include "tools/gv-synth/render.h"
#include "tools/gv-synth/studio.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gv::synth {

namespace fs = std::filesystem;

namespace {

void check(const SynthOptions& o) {
  if (o.cameras < 1) throw UsageError("--cameras must be at least 1, not " + std::to_string(o.cameras));
  if (o.cameras > 100) throw UsageError("--cameras must be at most 100, not " + std::to_string(o.cameras));
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    throw UsageError("--size must be between 16x16 and 8192x8192");
  if (o.frames < 0 || o.frames > 10000) throw UsageError("--frames must be between 0 and 10000");
  for (const auto& m : o.motions)
    if (!is_motion(m)) throw UsageError("unknown motion '" + m + "' (see --help for the motions)");
  if (!(o.distortion >= -0.5 && o.distortion <= 0.5)) throw UsageError("--distortion must be in [-0.5, 0.5]");
  if (!(o.grid_step >= 0.004 && o.grid_step <= 0.05)) throw UsageError("--grid-step must be in [0.004, 0.05] metres");
  if (o.supersampling < 1 || o.supersampling > 8) throw UsageError("--supersampling must be between 1 and 8");
}

// What DIR/truth/synth.json records: everything that decides the bytes of the capture.
nlohmann::ordered_json description(const SynthOptions& o, const std::vector<std::string>& motions, const Actor& a) {
  nlohmann::ordered_json j;
  j["seed"] = o.seed;
  j["cameras"] = o.cameras;
  j["size"] = {o.width, o.height};
  j["frames"] = o.frames;
  j["motions"] = motions;
  j["distortion"] = o.distortion;
  j["grid_step"] = o.grid_step;
  j["supersampling"] = o.supersampling;
  // Only a varied performance is named, so that an exact capture's record, and with it the check that a
  // folder holds the same capture, is what it was before performances had a name.
  if (o.performance != Performance::exact) j["performance"] = performance_name(o.performance);
  j["actor"] = {{"height", a.height}, {"build", a.build}, {"vertices", a.rest.n_vertices()},
                {"faces", a.rest.n_faces()}};
  return j;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.flush()) throw Error(p.string(), "cannot write");
}

// DIR may be replaced when it is absent, empty, or holds the very capture about to be written.
void check_output(const fs::path& dir, const std::string& wanted, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw Error(dir.string(), "exists and is not a folder");
  if (force || fs::is_empty(dir, ec)) return;
  fs::path marker = dir / "truth" / "synth.json";
  if (fs::exists(marker, ec) && read_text(marker) == wanted) return;
  throw Error(dir.string(), "holds a different capture (use --force to replace it)");
}

// Removes the temporary tree unless the run got as far as renaming it into place.
void write_png(const fs::path& p, const cv::Mat& image) {
  if (!gv::write_png(p, image)) throw Error(p.string(), "cannot write");
}

nlohmann::ordered_json motion_truth(const Actor& actor, const Motion& m) {
  nlohmann::ordered_json j;
  j["motion"] = m.name;
  j["frame_rate"] = kFrameRate;
  j["frames"] = m.poses.size();
  j["cycle"] = m.cycle;
  j["cycle_displacement"] = {m.cycle_displacement.x(), m.cycle_displacement.y(), m.cycle_displacement.z()};
  j["heel_strikes"] = {{"left", m.heel_strikes[0]}, {"right", m.heel_strikes[1]}};
  auto root = nlohmann::ordered_json::array(), heading = nlohmann::ordered_json::array(),
       heels = nlohmann::ordered_json::array();
  for (const auto& p : m.poses) {
    root.push_back({p.root.x(), p.root.y(), p.root.z()});
    heading.push_back(p.heading);
    Eigen::Vector3d l = heel(actor, p, 0), r = heel(actor, p, 1);
    heels.push_back({{l.x(), l.y(), l.z()}, {r.x(), r.y(), r.z()}});
  }
  j["root"] = root;
  j["heading"] = heading;
  j["heels"] = heels;
  return j;
}

// The actor's shadow: a broad soft one under the pelvis and a tighter one under each foot, fading as
// the foot lifts.
std::vector<Shadow> shadows(const Actor& actor, const Pose& pose) {
  std::vector<Shadow> s;
  s.push_back({pose.root.head<2>(), 0.35, 0.3});
  for (int side = 0; side < 2; ++side) {
    Eigen::Vector3d h = heel(actor, pose, side);
    auto G = bone_transforms(actor, pose);
    Eigen::Vector3d toe = G[std::size_t(side == 0 ? kFootL : kFootR)] * actor.bones[std::size_t(side == 0 ? kFootL : kFootR)].tail;
    Eigen::Vector3d mid = 0.5 * (h + toe);
    s.push_back({mid.head<2>(), 0.14, 0.45 * std::exp(-std::max(0.0, mid.z()) / 0.1)});
  }
  return s;
}

} // namespace

void synthesize(const SynthOptions& options) {
  check(options);
  std::vector<std::string> motions = options.motions.empty() ? motion_names() : options.motions;
  if (options.output.empty()) throw UsageError("-o DIR is required");
  fs::path dir = fs::path(options.output).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();

  Actor actor = make_actor(options.seed, options.grid_step);
  std::string wanted = description(options, motions, actor).dump(2) + "\n";
  check_output(dir, wanted, options.force);

  // The capture appears whole or not at all: the old one (the same capture, or replaced by --force) goes
  // only once the new one is complete.
  std::error_code ec;
  if (!dir.parent_path().empty()) fs::create_directories(dir.parent_path(), ec); // -o a/b/capture makes a/b
  AtomicFolder tmp(dir);
  if (!fs::create_directories(tmp.temp_path() / "truth", ec)) throw Error(dir.string(), "cannot create: " + ec.message());

  Rig rig = studio_rig(options.cameras, options.width, options.height, options.distortion);
  write_rig(rig, (tmp.temp_path() / "cameras.yaml").string());
  write_text(tmp.temp_path() / "truth" / "synth.json", wanted);

  std::vector<Backdrop> backdrops(rig.cameras.size());
  parallel_for(rig.cameras.size(), [&](std::size_t c) { backdrops[c] = make_backdrop(rig.cameras[c]); });

  std::vector<Motion> clips;
  std::size_t total_frames = 0;
  for (const auto& name : motions) {
    clips.push_back(make_motion(actor, name, options.seed, options.frames, options.performance));
    total_frames += clips.back().poses.size();
  }
  Progress progress("frames", total_frames);
  Timer rendering("render");
  for (std::size_t mi = 0; mi < clips.size(); ++mi) {
    const Motion& m = clips[mi];
    fs::path truth = tmp.temp_path() / "truth" / m.name;
    for (const auto& cam : rig.cameras) {
      fs::create_directories(tmp.temp_path() / m.name / cam.name);
      fs::create_directories(truth / "mask" / cam.name);
    }
    for (std::size_t f = 0; f < m.poses.size(); ++f) {
      Mesh posed = pose_mesh(actor, m.poses[f]);
      std::string frame = Capture::frame_name(int(f));
      write_mesh(posed, (truth / (frame + ".ply")).string());
      auto shadow = shadows(actor, m.poses[f]);
      parallel_for(rig.cameras.size(), [&](std::size_t c) {
        const Camera& cam = rig.cameras[c];
        std::uint64_t noise = mix(mix(mix(options.seed, mi), f), c);
        View v = render_view(cam, backdrops[c], actor, posed, shadow, noise, options.supersampling);
        write_png(tmp.temp_path() / m.name / cam.name / (frame + ".png"), v.image);
        write_png(truth / "mask" / cam.name / (frame + ".png"), v.mask);
      });
      progress.step();
    }
    write_text(truth / "motion.json", motion_truth(actor, m).dump(1) + "\n");
  }
  double seconds = rendering.stop();
  stats()["frames"] = total_frames;
  stats()["seconds_per_frame"] = total_frames ? seconds / double(total_frames) : 0.0;

  tmp.commit();
}

} // namespace gv::synth
