#include "tools/gv-synth/actor.h"

#include "libshared/error.h"
#include "tools/gv-synth/marching_tetrahedra.h"
#include "tools/gv-synth/noise.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace gv::synth {

namespace {

using Eigen::Vector3d;

double capsule_distance(const Shape& s, const Vector3d& p) {
  Vector3d ab = s.b - s.a;
  double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (s.a + t * ab)).norm() - (s.ra + t * (s.rb - s.ra));
}

// Inigo Quilez's bound for an ellipsoid: exact on the surface, close to the distance near it.
double ellipsoid_distance(const Shape& s, const Vector3d& p) {
  Vector3d q = p - s.a;
  double k0 = (q.array() / s.axes.array()).matrix().norm();
  double k1 = (q.array() / (s.axes.array() * s.axes.array())).matrix().norm();
  if (k1 == 0) return -s.axes.minCoeff();
  return k0 * (k0 - 1) / k1;
}

double shape_distance(const Shape& s, const Vector3d& p) {
  return s.ellipsoid ? ellipsoid_distance(s, p) : capsule_distance(s, p);
}

// Polynomial smooth minimum: joins the pieces with fillets of radius about k.
double smooth_min(double a, double b, double k) {
  double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b + h * (a - b) - k * h * (1 - h);
}

// Distance from p to a bone's tapered capsule: what the skinning weights fall off with.
double bone_distance(const Bone& bone, const Vector3d& p) {
  Shape s;
  s.a = bone.head;
  s.b = bone.tail;
  s.ra = bone.head_radius;
  s.rb = bone.tail_radius;
  return capsule_distance(s, p);
}

Vector3d pick(Random& rng, const std::vector<Vector3d>& palette) {
  return palette[std::size_t(rng.integer(0, int(palette.size()) - 1))];
}

// Clothes and skin from fixed palettes with a little jitter. No blue and no green anywhere: the actor
// has to key out against either screen.
Style make_style(Random& rng, double height) {
  Style st;
  auto jitter = [&](Vector3d c) {
    for (int i = 0; i < 3; ++i) c[i] = std::clamp(c[i] * rng.uniform(0.9, 1.1), 0.02, 0.95);
    return c;
  };
  st.skin = jitter(pick(rng, {{0.80, 0.60, 0.48}, {0.65, 0.45, 0.33}, {0.45, 0.30, 0.22}, {0.88, 0.70, 0.58}}));
  st.hair = jitter(pick(rng, {{0.08, 0.06, 0.05}, {0.25, 0.15, 0.08}, {0.55, 0.40, 0.20}, {0.15, 0.10, 0.08}}));
  st.shirt = jitter(pick(rng, {{0.80, 0.15, 0.12}, {0.90, 0.55, 0.10}, {0.85, 0.80, 0.70}, {0.70, 0.20, 0.45},
                               {0.95, 0.85, 0.25}}));
  st.shirt_stripe = jitter(pick(rng, {{0.95, 0.93, 0.88}, {0.20, 0.15, 0.12}, {0.55, 0.10, 0.10}}));
  st.trousers = jitter(pick(rng, {{0.25, 0.23, 0.22}, {0.45, 0.35, 0.25}, {0.70, 0.62, 0.45}, {0.40, 0.12, 0.10},
                                  {0.12, 0.11, 0.11}}));
  st.shoes = jitter(pick(rng, {{0.10, 0.08, 0.07}, {0.85, 0.83, 0.80}, {0.40, 0.22, 0.12}}));
  st.stripe_period = rng.uniform(0.05, 0.11);
  st.sleeve_length = rng.uniform(0.08, 0.22) * height / 1.75;
  return st;
}

} // namespace

double body_distance(const Actor& actor, const Vector3d& p) {
  double d = 1e9;
  for (const auto& s : actor.shapes) d = smooth_min(d, shape_distance(s, p), actor.blend);
  return d;
}

namespace {

void build_skeleton(Actor& a, Random& rng) {
  const double H = a.height, s = H / 1.75, b = a.build;
  const double hip_z = 0.53 * H, waist_z = 0.62 * H, chest_z = 0.72 * H, shoulder_z = 0.81 * H,
               neck_z = 0.83 * H, head_base = 0.87 * H, knee_z = 0.285 * H, ankle_z = 0.052 * H;
  const double hip_w = 0.1 * s * b, shoulder_w = 0.19 * s * b;
  const double abduction = rng.uniform(0.46, 0.54), leg_spread = 0.03 * s;
  const double upper_arm = 0.17 * H, forearm = 0.15 * H, hand = 0.1 * s;
  auto bone = [&](const char* name, int parent, Vector3d head, Vector3d tail, double rh, double rt, Part part) {
    a.bones.push_back({name, parent, head, tail, rh, rt, part});
  };
  bone("pelvis", -1, {0, 0, hip_z}, {0, 0, waist_z}, 0.15 * s * b, 0.13 * s * b, Part::torso);
  bone("spine", kPelvis, {0, 0, waist_z}, {0, 0, chest_z}, 0.13 * s * b, 0.15 * s * b, Part::torso);
  bone("chest", kSpine, {0, 0, chest_z}, {0, 0, neck_z}, 0.15 * s * b, 0.1 * s * b, Part::torso);
  bone("neck", kChest, {0, 0, neck_z}, {0.01 * s, 0, head_base}, 0.05 * s, 0.05 * s, Part::neck);
  bone("head", kNeck, {0.01 * s, 0, head_base}, {0.01 * s, 0, H - 0.04 * s}, 0.09 * s, 0.09 * s, Part::head);
  for (int side = 0; side < 2; ++side) {
    double y = side == 0 ? 1 : -1;
    Vector3d dir(0, y * std::sin(abduction), -std::cos(abduction));
    Vector3d shoulder(0, y * shoulder_w, shoulder_z), elbow = shoulder + upper_arm * dir,
        wrist = elbow + forearm * dir, fingers = wrist + hand * dir;
    int base = side == 0 ? kUpperArmL : kUpperArmR;
    bone(side == 0 ? "upper_arm.L" : "upper_arm.R", kChest, shoulder, elbow, 0.05 * s * b, 0.04 * s * b, Part::arm);
    bone(side == 0 ? "forearm.L" : "forearm.R", base, elbow, wrist, 0.04 * s * b, 0.03 * s, Part::arm);
    bone(side == 0 ? "hand.L" : "hand.R", base + 1, wrist, fingers, 0.03 * s, 0.025 * s, Part::hand);
  }
  for (int side = 0; side < 2; ++side) {
    double y = side == 0 ? 1 : -1;
    Vector3d hip(0, y * hip_w, hip_z), knee(0.005 * s, y * (hip_w + leg_spread * 0.5), knee_z),
        ankle(0, y * (hip_w + leg_spread), ankle_z), toe(0.17 * s, y * (hip_w + leg_spread), 0.035 * s);
    int base = side == 0 ? kThighL : kThighR;
    bone(side == 0 ? "thigh.L" : "thigh.R", kPelvis, hip, knee, 0.085 * s * b, 0.055 * s * b, Part::leg);
    bone(side == 0 ? "shin.L" : "shin.R", base, knee, ankle, 0.055 * s * b, 0.04 * s, Part::leg);
    bone(side == 0 ? "foot.L" : "foot.R", base + 1, ankle, toe, 0.045 * s, 0.035 * s, Part::foot);
  }
  a.style.hem_height = hip_z + rng.uniform(0.02, 0.08) * s;
  a.style.trouser_end = ankle_z + 0.03 * s;
}

void build_shapes(Actor& a) {
  const double H = a.height, s = H / 1.75, b = a.build;
  auto capsule = [&](Vector3d p, Vector3d q, double rp, double rq) {
    Shape sh;
    sh.a = p;
    sh.b = q;
    sh.ra = rp;
    sh.rb = rq;
    a.shapes.push_back(sh);
  };
  auto ellipsoid = [&](Vector3d c, Vector3d axes) {
    Shape sh;
    sh.ellipsoid = true;
    sh.a = c;
    sh.axes = axes;
    a.shapes.push_back(sh);
  };
  const auto& B = a.bones;
  ellipsoid({0, 0, B[kPelvis].head.z() + 0.03 * s}, Vector3d(0.11, 0.17, 0.11) * s * b);
  ellipsoid({0, 0, B[kSpine].head.z()}, Vector3d(0.1, 0.14, 0.12) * s * b);
  ellipsoid({0.005 * s, 0, B[kChest].head.z() + 0.02 * s}, Vector3d(0.11, 0.165, 0.14) * s * b);
  // The loose shirt's flare just above its hem.
  ellipsoid({0, 0, a.style.hem_height + 0.03 * s}, Vector3d(0.125, 0.178, 0.06) * s * b);
  capsule(B[kNeck].head - Vector3d(0, 0, 0.03 * s), B[kNeck].tail, 0.05 * s, 0.048 * s);
  ellipsoid({0.015 * s, 0, 0.925 * H}, Vector3d(0.1, 0.085, 0.115) * s);
  for (int bone : {kUpperArmL, kForearmL, kUpperArmR, kForearmR, kThighL, kShinL, kThighR, kShinR})
    capsule(B[bone].head, B[bone].tail, B[bone].head_radius, B[bone].tail_radius);
  // Shoulders: from the top of the chest out to each arm's joint.
  for (int arm : {kUpperArmL, kUpperArmR})
    capsule(Vector3d(0, 0, B[arm].head.z() - 0.03 * s), B[arm].head, 0.065 * s * b, 0.052 * s * b);
  for (int hand : {kHandL, kHandR}) capsule(B[hand].head, B[hand].tail, 0.032 * s, 0.027 * s);
  for (int foot : {kFootL, kFootR}) {
    const Bone& f = B[foot];
    capsule(f.head, Vector3d(f.head.x() - 0.03 * s, f.head.y(), 0.045 * s), 0.04 * s, 0.045 * s);
    capsule(Vector3d(f.head.x() - 0.03 * s, f.head.y(), 0.045 * s), f.tail, 0.045 * s, 0.035 * s);
  }
}

// Weights fall off with the distance to each bone's capsule beyond the nearest one's, so joints blend
// over a few centimetres and the middle of a limb follows its own bone alone.
void build_weights(Actor& a) {
  const double falloff = 0.02 * a.height / 1.75;
  const double hem_z = a.style.hem_height;
  std::size_t n = a.rest.n_vertices();
  a.skin_bones.resize(n);
  a.skin_weights.resize(n);
  a.dominant_bone.resize(n);
  a.hem_weight.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    auto q = a.rest.point(Mesh::VertexHandle(int(v)));
    Vector3d p(q[0], q[1], q[2]);
    std::vector<std::pair<double, int>> d;
    for (int bi = 0; bi < kBoneCount; ++bi) d.emplace_back(bone_distance(a.bones[std::size_t(bi)], p), bi);
    std::sort(d.begin(), d.end());
    double total = 0;
    for (int k = 0; k < 4; ++k) {
      double w = std::exp(-(d[std::size_t(k)].first - d[0].first) / falloff);
      if (w < 1e-3) w = 0;
      a.skin_bones[v][std::size_t(k)] = d[std::size_t(k)].second;
      a.skin_weights[v][std::size_t(k)] = w;
      total += w;
    }
    for (auto& w : a.skin_weights[v]) w /= total;
    a.dominant_bone[v] = d[0].second;
    // The hem swings most at its edge and not at all 12 cm above it or 4 cm below (the thighs).
    double torso = 0;
    for (int k = 0; k < 4; ++k)
      if (a.skin_bones[v][std::size_t(k)] <= kSpine) torso += a.skin_weights[v][std::size_t(k)];
    double z = p.z() - hem_z, above = 0.12 * a.height / 1.75, below = 0.04 * a.height / 1.75;
    double profile = z >= 0 ? std::max(0.0, 1 - z / above) : std::max(0.0, 1 + z / below);
    a.hem_weight[v] = torso * profile * profile * (3 - 2 * profile);
  }
}

// Components, edge-manifoldness and genus, without the shared topology module: make_actor refuses a
// seed whose skin is not a sphere rather than hand a later stage a bad surface.
void check_sphere(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  std::vector<int> parent(mesh.n_vertices());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  auto root = [&](int v) {
    while (parent[std::size_t(v)] != v) v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
    return v;
  };
  for (auto f : mesh.faces()) {
    std::vector<int> v;
    for (auto fv : mesh.fv_range(f)) v.push_back(fv.idx());
    for (int k = 0; k < 3; ++k) {
      int a = v[std::size_t(k)], b = v[std::size_t((k + 1) % 3)];
      ++edges[std::minmax(a, b)];
      parent[std::size_t(root(a))] = root(b);
    }
  }
  for (auto& [edge, count] : edges)
    if (count != 2) throw Error("", "actor skin has an edge with " + std::to_string(count) + " faces");
  long components = 0;
  for (std::size_t i = 0; i < parent.size(); ++i) components += root(int(i)) == int(i);
  long euler = long(mesh.n_vertices()) - long(edges.size()) + long(mesh.n_faces());
  if (components != 1 || euler != 2)
    throw Error("", "actor skin has " + std::to_string(components) + " components and genus " +
                        std::to_string((2 * components - euler) / 2) + ", not one sphere");
}

} // namespace

Actor make_actor(std::uint64_t seed, double grid_step) {
  Actor a;
  a.seed = seed;
  Random rng(mix(seed, 0xac7047));
  a.height = rng.uniform(1.62, 1.88);
  a.build = rng.uniform(0.88, 1.12);
  a.style = make_style(rng, a.height);
  a.hem_frequency = rng.uniform(1.2, 1.7);
  a.hem_damping = rng.uniform(0.18, 0.3);
  build_skeleton(a, rng);
  build_shapes(a);

  Grid grid;
  grid.step = grid_step;
  grid.origin = Vector3d(-0.22, -0.62, -0.03) * a.height / 1.75;
  Vector3d extent = Vector3d(0.48, 1.24, 0) * a.height / 1.75 + Vector3d(0, 0, a.height + 0.06);
  grid.nx = int(std::ceil(extent.x() / grid_step)) + 1;
  grid.ny = int(std::ceil(extent.y() / grid_step)) + 1;
  grid.nz = int(std::ceil(extent.z() / grid_step)) + 1;
  a.rest = marching_tetrahedra(grid, [&](const Vector3d& p) {
    // The soles are flat: cut the body at the floor.
    return std::max(body_distance(a, p), -p.z());
  });
  check_sphere(a.rest);
  auto material = OpenMesh::VPropHandleT<OpenMesh::Vec3d>();
  a.rest.add_property(material, kMaterialProperty);
  for (auto v : a.rest.vertices()) a.rest.property(material, v) = a.rest.point(v);
  a.rest.update_normals();
  build_weights(a);
  return a;
}

} // namespace gv::synth
