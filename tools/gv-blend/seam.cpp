#include "tools/gv-blend/seam.h"

#include "formats/geometry_video.h"
#include "formats/motion_graph.h"
#include "formats/rig.h"
#include "libshared/error.h"
#include "libshared/floor_frame.h"
#include "libshared/octahedral.h"
#include "libshared/parallel_for.h"
#include "libshared/point_mesh_distance.h"
#include "libshared/root_placement.h"

#include <algorithm>
#include <filesystem>
#include <map>

namespace gv::blend {

namespace fs = std::filesystem;

namespace {

using Surface = Eigen::MatrixX3d;

// A clip's frames in the floor frame, and its roots there.
struct Frames {
  int size = 0; // N of the geometry images
  std::vector<Surface> surface;
  std::vector<RootPose> root;
};

Frames read_frames(const std::string& path, const MotionClip& c, const FloorFrame& floor) {
  Frames out;
  GeometryVideoReader reader(path);
  out.size = reader.header().size;
  GeometryImage image;
  while (reader.read(image)) {
    Surface S(static_cast<Eigen::Index>(image.position.size()), 3);
    for (std::size_t p = 0; p < image.position.size(); ++p)
      S.row(static_cast<Eigen::Index>(p)) = floor.to_floor(image.position[p].cast<double>()).transpose();
    out.surface.push_back(std::move(S));
  }
  for (RootPose r : c.root) {
    r.position = floor.to_floor(r.position);
    out.root.push_back(r);
  }
  return out;
}

// The 99th percentile of the distances from each surface's points to the other surface.
double change(const Surface& a, const Surface& b, const Eigen::MatrixX3i& F) {
  const PointMeshDistance to_a(a, F), to_b(b, F);
  std::vector<double> d;
  for (const auto& c : to_b.closest(a)) d.push_back(std::sqrt(c.squared_distance));
  for (const auto& c : to_a.closest(b)) d.push_back(std::sqrt(c.squared_distance));
  auto at = d.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(d.size() - 1));
  std::nth_element(d.begin(), at, d.end());
  return *at;
}

Eigen::MatrixX3i octahedral_faces(int N) {
  const auto triangles = octahedral_triangles(N);
  Eigen::MatrixX3i F(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t) F.row(static_cast<Eigen::Index>(t)) << triangles[t][0], triangles[t][1], triangles[t][2];
  return F;
}

Surface as_surface(const GeometryImage& g) {
  Surface S(static_cast<Eigen::Index>(g.position.size()), 3);
  for (std::size_t p = 0; p < g.position.size(); ++p) S.row(static_cast<Eigen::Index>(p)) = g.position[p].cast<double>().transpose();
  return S;
}

Surface placed(const Surface& s, const Eigen::Isometry3d& t) {
  return ((s * t.linear().transpose()).rowwise() + t.translation().transpose()).eval();
}

} // namespace

double surface_change(const GeometryImage& a, const GeometryImage& b, const Eigen::Isometry3d& b_to_a) {
  return change(as_surface(a), placed(as_surface(b), b_to_a), octahedral_faces(a.size));
}

std::vector<Crossing> measure_seams(const std::string& graph_path, const std::string& rig, const std::string& reference) {
  const MotionGraph graph = read_motion_graph(graph_path);
  const std::string reference_path = reference.empty() ? graph_path : reference;
  const MotionGraph motion_graph = read_motion_graph(reference_path);
  FloorFrame floor;
  if (!rig.empty()) {
    const Rig r = read_rig(rig);
    floor = FloorFrame::from_rig(r.up, r.floor);
  }
  auto read_all = [&](const MotionGraph& g, const std::string& path_of_graph, std::map<std::string, Frames>& into) {
    const fs::path base = fs::path(path_of_graph).parent_path();
    int N = 0;
    for (const auto* list : {&g.clips, &g.transitions})
      for (const MotionClip& c : *list) {
        const std::string path = (base / c.video).lexically_normal().string();
        N = into.emplace(c.name, read_frames(path, c, floor)).first->second.size;
      }
    return N;
  };
  std::map<std::string, Frames> frames, reference_frames;
  const int N = read_all(graph, graph_path, frames);
  if (!reference.empty()) {
    read_all(motion_graph, reference_path, reference_frames);
    for (const auto& [name, f] : frames) {
      auto r = reference_frames.find(name);
      if (r == reference_frames.end() || r->second.surface.size() != f.surface.size() || r->second.surface.front().rows() != f.surface.front().rows())
        throw Error(reference_path, "not a graph of the same clips and frames as " + graph_path + " (" + name + ")");
    }
  }
  const std::map<std::string, Frames>& moving = reference.empty() ? frames : reference_frames;
  const Eigen::MatrixX3i F = octahedral_faces(N);

  // One crossing: frame f of `a`, then frame g of `b` placed where the player puts it.
  struct Job {
    std::string name;
    const Frames *a, *b;
    int f, g;
    const Frames *a_motion, *b_motion;
  };
  std::vector<Job> jobs;
  for (const MotionClip& c : graph.clips)
    if (c.cyclic)
      jobs.push_back({c.name + ": end → start", &frames.at(c.name), &frames.at(c.name), c.frames - 1, 0, &moving.at(c.name), &moving.at(c.name)});
  for (const MotionClip& t : graph.transitions) {
    for (int l : t.leave)
      jobs.push_back({t.from + " → " + t.name, &frames.at(t.from), &frames.at(t.name), l, 0, &moving.at(t.from), &moving.at(t.name)});
    for (int e : t.enter)
      jobs.push_back({t.name + " → " + t.to, &frames.at(t.name), &frames.at(t.to), t.frames - 1, e, &moving.at(t.name), &moving.at(t.to)});
  }
  std::vector<Crossing> out(jobs.size());
  parallel_for(jobs.size(), [&](std::size_t i) {
    const Job& j = jobs[i];
    const Eigen::Isometry3d where = floor_pose(j.a->root[static_cast<std::size_t>(j.f)]) * step_after(j.a->root, j.f) *
                                    floor_pose(j.b->root[static_cast<std::size_t>(j.g)]).inverse();
    out[i].name = j.name;
    out[i].change = change(j.a->surface[static_cast<std::size_t>(j.f)], placed(j.b->surface[static_cast<std::size_t>(j.g)], where), F);
    // The clips' own changes around it: up to 4 frame pairs before it in `a`, up to 4 after it in `b`.
    std::vector<double> around;
    const auto &a = j.a_motion->surface, &b = j.b_motion->surface;
    for (int k = std::max(0, j.f - 4); k < j.f; ++k)
      around.push_back(change(a[static_cast<std::size_t>(k)], a[static_cast<std::size_t>(k) + 1], F));
    const int last = static_cast<int>(b.size()) - 1;
    for (int k = j.g; k < std::min(last, j.g + 4); ++k)
      around.push_back(change(b[static_cast<std::size_t>(k)], b[static_cast<std::size_t>(k) + 1], F));
    if (!around.empty()) {
      auto mid = around.begin() + static_cast<std::ptrdiff_t>(around.size() / 2);
      std::nth_element(around.begin(), mid, around.end());
      out[i].motion = *mid;
    }
  });
  return out;
}

} // namespace gv::blend
