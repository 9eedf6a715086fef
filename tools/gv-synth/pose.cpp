#include "tools/gv-synth/pose.h"

#include "tools/gv-synth/texture.h"

namespace gv::synth {

std::vector<Eigen::Affine3d> bone_transforms(const Actor& actor, const Pose& pose) {
  std::vector<Eigen::Affine3d> G(actor.bones.size());
  for (std::size_t b = 0; b < actor.bones.size(); ++b) {
    const Bone& bone = actor.bones[b];
    Eigen::Affine3d rotation(pose.rotation[b]);
    if (bone.parent < 0)
      G[b] = Eigen::Translation3d(pose.root) * Eigen::AngleAxisd(pose.heading, Eigen::Vector3d::UnitZ()) * rotation *
             Eigen::Translation3d(-bone.head);
    else
      G[b] = G[std::size_t(bone.parent)] * Eigen::Translation3d(bone.head) * rotation * Eigen::Translation3d(-bone.head);
  }
  return G;
}

Mesh pose_mesh(const Actor& actor, const Pose& pose) {
  auto G = bone_transforms(actor, pose);
  Mesh mesh = actor.rest;
  for (auto v : mesh.vertices()) {
    std::size_t i = std::size_t(v.idx());
    auto q = actor.rest.point(v);
    Eigen::Vector3d p(q[0], q[1], q[2]), x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      double w = actor.skin_weights[i][std::size_t(k)];
      if (w > 0) x += w * (G[std::size_t(actor.skin_bones[i][std::size_t(k)])] * p);
    }
    x += actor.hem_weight[i] * pose.hem;
    mesh.set_point(v, Mesh::Point(x.x(), x.y(), x.z()));
    Eigen::Vector3d c = 255.0 * albedo(actor, actor.dominant_bone[i], p) + Eigen::Vector3d::Constant(0.5);
    mesh.set_color(v, Mesh::Color(static_cast<unsigned char>(c.x()), static_cast<unsigned char>(c.y()),
                                  static_cast<unsigned char>(c.z())));
  }
  mesh.update_normals();
  return mesh;
}

} // namespace gv::synth
