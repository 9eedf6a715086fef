#include "libshared/sphere_embedding.h"

#include "libshared/spherical_area.h"
#include "libshared/spherical_orientation.h"

#include <Eigen/Geometry>
#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <cmath>
#include <numbers>

namespace gv {

bool SphereEmbedding::embedding() const { return problem().empty(); }

std::string SphereEmbedding::problem() const {
  if (faces == 0) return "has no faces";
  if (folded > 0)
    return "is not an embedding: " + std::to_string(folded) + " of " + std::to_string(faces) +
           " triangles folded or degenerate";
  if (!(std::abs(coverage - 1) <= 1e-3)) return "covers the sphere " + std::to_string(coverage) + " times, not once";
  return "";
}

template <class Vec3>
SphereEmbedding sphere_embedding(const std::vector<Vec3>& sphere, const std::vector<std::array<int, 3>>& faces) {
  SphereEmbedding e;
  e.faces = static_cast<long>(faces.size());
  double area = 0;
  for (const auto& t : faces) {
    const Vec3 &a = sphere[static_cast<std::size_t>(t[0])], &b = sphere[static_cast<std::size_t>(t[1])],
               &c = sphere[static_cast<std::size_t>(t[2])];
    if (!(spherical_orientation(a, b, c) > 0)) ++e.folded;
    area += spherical_area(a, b, c);
  }
  e.coverage = area / (4 * std::numbers::pi);
  return e;
}

template SphereEmbedding sphere_embedding(const std::vector<OpenMesh::Vec3d>&, const std::vector<std::array<int, 3>>&);
template SphereEmbedding sphere_embedding(const std::vector<Eigen::Vector3d>&, const std::vector<std::array<int, 3>>&);

} // namespace gv
