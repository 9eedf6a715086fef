#pragma once
// gv-synth's actor: a skeleton of bones, a closed genus-0 skin in the rest pose (the smooth union of
// one rounded shape per bone, cut out by marching tetrahedra), linear-blend skinning weights, a loose
// shirt hem that swings on a spring, and the clothes' colours. Everything follows from one seed.
//
// The rest frame: metres, z up, the soles at z = 0, facing +x, the actor's left at +y. Arms hang away
// from the body (an A pose) and rotate only about the lateral axis, so no limb ever touches the body.
#include "libshared/mesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gv::synth {

// What a bone's skin is made of, for the texture.
enum class Part : std::uint8_t { head, neck, torso, arm, hand, leg, foot };

struct Bone {
  std::string name;
  int parent = -1;           // index of the parent bone; -1 for the pelvis, the root
  Eigen::Vector3d head, tail; // rest-pose joint (the pivot) and end
  double head_radius = 0, tail_radius = 0;
  Part part = Part::torso;
};

// Indices of the bones make_actor builds.
enum BoneId : int {
  kPelvis, kSpine, kChest, kNeck, kHead,
  kUpperArmL, kForearmL, kHandL, kUpperArmR, kForearmR, kHandR,
  kThighL, kShinL, kFootL, kThighR, kShinR, kFootR,
  kBoneCount
};

// One rounded piece of the skin: a tapered capsule from a to b, or an ellipsoid centred at a with
// semi-axes `axes`.
struct Shape {
  bool ellipsoid = false;
  Eigen::Vector3d a, b, axes;
  double ra = 0, rb = 0;
};

struct Style {
  Eigen::Vector3d skin, hair, shirt, shirt_stripe, trousers, shoes; // linear RGB albedo in [0, 1]
  double stripe_period = 0.08;  // metres between the shirt's stripes
  double sleeve_length = 0.12;  // metres of sleeve along the upper arm
  double hem_height = 0.9;      // z of the shirt's lower edge in the rest pose
  double trouser_end = 0.1;     // z where the trousers stop above the shoes
};

struct Actor {
  std::uint64_t seed = 0;
  double height = 1.75, build = 1.0;
  std::vector<Bone> bones;
  std::vector<Shape> shapes; // smooth-unioned into the skin
  double blend = 0.03;       // smooth-union radius, metres
  Style style;
  // The rest-pose skin; its "material" property is each vertex's rest position.
  Mesh rest;
  // Per vertex: up to four bones and their weights (summing to 1), the bone that dominates, and how much
  // the vertex follows the hem's swing (0 away from the hem).
  std::vector<std::array<int, 4>> skin_bones;
  std::vector<std::array<double, 4>> skin_weights;
  std::vector<int> dominant_bone;
  std::vector<double> hem_weight;
  // The hem's spring: natural frequency (Hz) and damping ratio.
  double hem_frequency = 1.4, hem_damping = 0.25;
};

// The actor of a seed; grid_step is the marching-tetrahedra spacing in metres (smaller = finer skin).
// Throws gv::Error("", ...) if the skin did not come out closed and genus 0.
Actor make_actor(std::uint64_t seed, double grid_step = 0.012);

// Signed distance (approximately) from a rest-pose point to the actor's skin, negative inside.
double body_distance(const Actor& actor, const Eigen::Vector3d& p);

} // namespace gv::synth
