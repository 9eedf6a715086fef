// sphmap_bench: the measuring half of scripts/bench-sphmap.
//   sphmap_bench quality MESH SPHERE.obj   the figures of a given spherical map of MESH (same vertex order:
//                                          Hoppe's *.sph_mplSphereParam.obj), as gv-sphmap's --stats has them
//   sphmap_bench actor GRID_STEP OUT.ply   gv-synth's actor (seed 1) in the rest pose, its skin sampled every
//                                          GRID_STEP metres: one shape at any face count, for the time curve
//   sphmap_bench parts SPHERE.ply SYNTH.json
//                                          per body part of a gv-synth truth mesh mapped by gv-sphmap: the
//                                          smallest spherical triangle and the part's share of the sphere
// Prints one JSON object (quality) or one line per part (parts) on stdout.
#include "formats/mesh.h"
#include "libshared/error.h"
#include "libshared/spherical_area.h"
#include "tools/gv-sphmap/map_quality.h"
#include "tools/gv-synth/actor.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

using gv::Mesh;
using gv::sphmap::Vec3;

int quality(const std::string& mesh_path, const std::string& sphere_path) {
  Mesh mesh = gv::read_mesh(mesh_path);
  const gv::MeshArrays reference = gv::read_raw_mesh(sphere_path);
  if (static_cast<std::size_t>(reference.V.rows()) != mesh.n_vertices())
    throw gv::Error(sphere_path, std::to_string(reference.V.rows()) + " vertices, the mesh has " +
                                     std::to_string(mesh.n_vertices()));
  std::vector<Vec3> sphere;
  for (Eigen::Index v = 0; v < reference.V.rows(); ++v)
    sphere.push_back(Vec3(reference.V(v, 0), reference.V(v, 1), reference.V(v, 2)).normalized());
  gv::sphmap::MapQuality q = gv::sphmap::map_quality(mesh, sphere);
  nlohmann::ordered_json out = {{"faces", mesh.n_faces()},
                                {"flipped", q.embedding.folded},
                                {"area_ratio", q.embedding.coverage},
                                {"density_max_over_min", q.density_ratio},
                                {"density_cv", q.density_cv},
                                {"l2_stretch", q.l2_stretch},
                                {"min_spherical_area", q.min_area}};
  std::cout << out.dump() << "\n";
  return 0;
}

int actor(const std::string& grid_step, const std::string& out) {
  gv::synth::Actor a = gv::synth::make_actor(1, std::stod(grid_step));
  gv::write_mesh(a.rest, out, false);
  return 0;
}

// The body part a bone belongs to, by side: "hand.L", "arm.R", "head", "torso".
std::string part_name(const gv::synth::Bone& bone) {
  using gv::synth::Part;
  std::string side = bone.name.size() > 2 && bone.name[bone.name.size() - 2] == '.' ? bone.name.substr(bone.name.size() - 2) : "";
  switch (bone.part) {
  case Part::head:
  case Part::neck: return "head";
  case Part::torso: return "torso";
  case Part::arm: return "arm" + side;
  case Part::hand: return "hand" + side;
  case Part::leg: return "leg" + side;
  case Part::foot: return "foot" + side;
  }
  return "torso";
}

// The bone whose rounded capsule lies nearest to a rest-pose point: the body part that point is skin of.
int nearest_bone(const gv::synth::Actor& actor, const Eigen::Vector3d& p) {
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < actor.bones.size(); ++b) {
    const auto& bone = actor.bones[b];
    Eigen::Vector3d axis = bone.tail - bone.head;
    double t = std::clamp((p - bone.head).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
    double radius = bone.head_radius + t * (bone.tail_radius - bone.head_radius);
    double distance = (p - (bone.head + t * axis)).norm() - radius;
    if (distance < best_distance) {
      best_distance = distance;
      best = static_cast<int>(b);
    }
  }
  return best;
}

struct PartFigures {
  long faces = 0;
  double min_area = std::numeric_limits<double>::infinity(), sphere_area = 0, surface_area = 0;
};

int parts(const std::string& sphere_path, const std::string& synth_json) {
  gv::MeshContents contents;
  Mesh mesh = gv::read_mesh(sphere_path, &contents);
  if (!contents.sphere || !contents.material)
    throw gv::Error(sphere_path, "needs the \"sphere\" and \"material\" properties (gv-sphmap of a truth mesh)");
  std::ifstream in(synth_json);
  if (!in) throw gv::Error(synth_json, "cannot open");
  nlohmann::json synth = nlohmann::json::parse(in);
  gv::synth::Actor actor = gv::synth::make_actor(synth.at("seed").get<std::uint64_t>(), synth.at("grid_step").get<double>());
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> sphere, material;
  mesh.get_property_handle(sphere, gv::kSphereProperty);
  mesh.get_property_handle(material, gv::kMaterialProperty);
  std::map<std::string, PartFigures> figures;
  double sphere_total = 0, surface_total = 0;
  for (auto f : mesh.faces()) {
    Vec3 s[3], p[3], m(0, 0, 0);
    int k = 0;
    for (auto v : mesh.fv_range(f)) {
      s[k] = mesh.property(sphere, v);
      p[k++] = mesh.point(v);
      m += mesh.property(material, v) / 3;
    }
    PartFigures& part = figures[part_name(actor.bones[nearest_bone(actor, {m[0], m[1], m[2]})])];
    double a = gv::spherical_area(s[0], s[1], s[2]);
    double surface = 0.5 * cross(p[1] - p[0], p[2] - p[0]).norm();
    ++part.faces;
    part.min_area = std::min(part.min_area, a);
    part.sphere_area += a;
    part.surface_area += surface;
    sphere_total += a;
    surface_total += surface;
  }
  for (auto& [name, part] : figures)
    std::printf("%-8s %7ld %12.3e %10.4f %10.4f\n", name.c_str(), part.faces, part.min_area / (4 * M_PI),
                part.sphere_area / sphere_total, part.surface_area / surface_total);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.size() == 3 && a[0] == "quality") return quality(a[1], a[2]);
    if (a.size() == 3 && a[0] == "actor") return actor(a[1], a[2]);
    if (a.size() == 3 && a[0] == "parts") return parts(a[1], a[2]);
    std::cerr << "usage: sphmap_bench quality MESH SPHERE.obj | actor GRID_STEP OUT.ply | parts SPHERE.ply SYNTH.json\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sphmap_bench: " << e.what() << "\n";
    return 1;
  }
}
