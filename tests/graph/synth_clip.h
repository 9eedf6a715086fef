#pragma once
// gv-synth's actor filmed straight into a geometry video, for gv-graph's tests, its golden cases and its
// benchmark: the true posed skin of every frame resampled by gv-remesh through one spherical map of the
// rest pose (gv-sphmap's stage; the posed skins share the rest pose's vertices), so that a clip of tens
// of frames takes seconds, not the minutes of the whole reconstruction. The truth is gv-synth's own
// (truth/<motion>/motion.json): root, heading and heel strikes per frame.
#include "formats/geometry_video.h"
#include "libshared/mesh.h"
#include "tools/gv-remesh/remesh.h"
#include "tools/gv-sphmap/sphmap.h"
#include "tools/gv-synth/actor.h"
#include "tools/gv-synth/motion.h"
#include "tools/gv-synth/pose.h"

#include <string>
#include <vector>

namespace gv::graph::testing {

// The actor and the spherical map its rest skin shares with every pose.
struct SynthStudio {
  synth::Actor actor;
  std::vector<sphmap::Vec3> sphere;
};

inline SynthStudio synth_studio(std::uint64_t seed = 1, double grid_step = 0.03) {
  SynthStudio s{synth::make_actor(seed, grid_step), {}};
  s.sphere = sphmap::spherical_map(s.actor.rest);
  return s;
}

// The N×N geometry image of one pose; `turn` rotates its spherical map (the same surface, another
// parameterization, as two frames of a real capture have).
inline GeometryImage synth_frame(const SynthStudio& studio, const synth::Pose& pose, int size,
                                 const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  Mesh posed = synth::pose_mesh(studio.actor, pose);
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> handle;
  if (!posed.get_property_handle(handle, kSphereProperty)) posed.add_property(handle, kSphereProperty);
  for (auto v : posed.vertices()) {
    const auto& d = studio.sphere[static_cast<std::size_t>(v.idx())];
    const Eigen::Vector3d t = turn * Eigen::Vector3d(d[0], d[1], d[2]);
    posed.property(handle, v) = OpenMesh::Vec3d(t.x(), t.y(), t.z());
  }
  remesh::RemeshOptions options;
  options.size = size;
  return remesh::remesh(remesh::spherical_mesh(posed, "synth", true), options);
}

// Writes the motion's frames as the geometry video `path` (16 bits, 25 fps). With `lap` > 0, the spherical
// map of frame f is rotated by turn^(f / lap): each lap of a cycle parameterized in its own way.
inline void write_synth_clip(const SynthStudio& studio, const synth::Motion& motion, int size, const std::string& path,
                             int lap = 0, const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  std::vector<GeometryImage> images;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  Eigen::Matrix3d turned = Eigen::Matrix3d::Identity();
  for (const synth::Pose& pose : motion.poses) {
    if (lap > 0 && !images.empty() && images.size() % static_cast<std::size_t>(lap) == 0) turned = turn * turned;
    images.push_back(synth_frame(studio, pose, size, turned));
    for (const auto& p : images.back().position) {
      lo = lo.cwiseMin(p.cast<double>());
      hi = hi.cwiseMax(p.cast<double>());
    }
  }
  GeometryVideoHeader h = geometry_video_quantisation(lo, hi, false, path);
  h.size = size;
  h.level = images.front().level();
  h.fps = synth::kFrameRate;
  h.frames = static_cast<int>(images.size());
  GeometryVideoWriter writer(path, h);
  for (const auto& g : images) writer.add(g, motion.name);
  writer.finish();
}

} // namespace gv::graph::testing
