#pragma once
// One frame of gv-synth's actor as gv-remesh meets it, for the tests and the benchmark: the true surface
// of a motion's frame, mapped onto the sphere by gv-sphmap's stage, and the tips of its limbs (hands,
// feet, the top of the head) found from the skeleton.
#include "libshared/mesh.h"
#include "libshared/mesh_arrays.h"
#include "libshared/point_mesh_distance.h"
#include "tools/gv-remesh/remesh.h"
#include "tools/gv-sphmap/sphmap.h"
#include "tools/gv-synth/actor.h"
#include "tools/gv-synth/motion.h"
#include "tools/gv-synth/pose.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace gv::remesh::testing {

struct LimbTip {
  std::string name;
  int vertex = -1; // of the actor's skin (rest and posed meshes share their vertex order)
};

// Per tip bone, the skin vertex it dominates that lies furthest along the bone, from its joint out: the
// fingertips of a hand, the toe of a foot, the crown of the head.
inline std::vector<LimbTip> limb_tips(const synth::Actor& actor) {
  const std::pair<const char*, int> bones[] = {{"hand_l", synth::kHandL}, {"hand_r", synth::kHandR},
                                               {"foot_l", synth::kFootL}, {"foot_r", synth::kFootR},
                                               {"head", synth::kHead}};
  std::vector<LimbTip> tips;
  for (auto [name, b] : bones) {
    const synth::Bone& bone = actor.bones[static_cast<std::size_t>(b)];
    const Eigen::Vector3d axis = (bone.tail - bone.head).normalized();
    LimbTip tip{name, -1};
    double best = -1e9;
    for (auto v : actor.rest.vertices()) {
      if (actor.dominant_bone[static_cast<std::size_t>(v.idx())] != b) continue;
      const auto& p = actor.rest.point(v);
      double along = (Eigen::Vector3d(p[0], p[1], p[2]) - bone.head).dot(axis);
      if (along > best) best = along, tip.vertex = v.idx();
    }
    tips.push_back(tip);
  }
  return tips;
}

// Gives a posed skin its "sphere" property from gv-sphmap's stage, turned by `turn` (a sphere map
// rotated against its surface, for the matching tests).
inline void map_onto_sphere(Mesh& posed, const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  std::vector<sphmap::Vec3> sphere = sphmap::spherical_map(posed);
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> handle;
  if (!posed.get_property_handle(handle, kSphereProperty)) posed.add_property(handle, kSphereProperty);
  for (auto v : posed.vertices()) {
    const auto& p = sphere[static_cast<std::size_t>(v.idx())];
    const Eigen::Vector3d t = turn * Eigen::Vector3d(p[0], p[1], p[2]);
    posed.property(handle, v) = OpenMesh::Vec3d(t.x(), t.y(), t.z());
  }
}

// The posed skin with its "sphere" property from gv-sphmap's stage.
inline Mesh mapped_frame(const synth::Actor& actor, const std::string& motion, std::uint64_t seed = 1) {
  synth::Motion m = synth::make_motion(actor, motion, seed, 1);
  Mesh posed = synth::pose_mesh(actor, m.poses.front());
  map_onto_sphere(posed);
  return posed;
}

// The N×N geometry image of a posed skin, its sphere map turned by `turn` first.
inline GeometryImage posed_image(Mesh posed, const std::string& name, int size,
                                 const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity()) {
  map_onto_sphere(posed, turn);
  RemeshOptions options;
  options.size = size;
  return remesh(spherical_mesh(posed, name, true), options);
}

// Distance (world units) from each tip of the posed mesh to the geometry image's surface.
inline std::vector<double> tip_distances(const Mesh& posed, const std::vector<LimbTip>& tips, const GeometryImage& image) {
  const MeshArrays surface = mesh_arrays(geometry_image_mesh(image));
  PointMeshDistance distance(surface.V, surface.F);
  std::vector<double> out;
  for (const auto& tip : tips) {
    const auto& p = posed.point(Mesh::VertexHandle(tip.vertex));
    out.push_back(std::sqrt(distance.closest(Eigen::Vector3d(p[0], p[1], p[2])).squared_distance));
  }
  return out;
}

} // namespace gv::remesh::testing
