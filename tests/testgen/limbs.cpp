// gv-testgen limbs OUT.ply [LEVEL [LENGTH]]: an icosphere pulled out into six narrow limbs along ±x, ±y,
// ±z — the shape that a spherical map squeezes hardest, as a person's arms and legs, in a few hundred
// faces. Genus 0, closed; no "sphere" property.
#include "tests/testgen/testgen.h"

#include "formats/mesh.h"
#include "libshared/error.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace gv::testgen {
namespace {

using Vec = OpenMesh::Vec3d;

int run(const std::vector<std::string>& args) {
  if (args.empty() || args.size() > 3) throw UsageError("limbs OUT.ply [LEVEL [LENGTH]]");
  int level = args.size() > 1 ? std::stoi(args[1]) : 2;
  double length = args.size() > 2 ? std::stod(args[2]) : 3.0;
  if (level < 0 || level > 7) throw UsageError("limbs: LEVEL must be 0..7");
  auto [points, faces] = unit_icosphere(level);
  Mesh mesh;
  for (auto& p : points) {
    // Radial growth only near the six axes, so that each limb stays narrow along its length.
    double pull = 0;
    for (int k = 0; k < 3; ++k) pull = std::max(pull, std::pow(std::abs(p[k]), 24));
    mesh.add_vertex(p * (1 + length * pull));
  }
  for (auto [a, b, c] : faces)
    mesh.add_face(Mesh::VertexHandle(a), Mesh::VertexHandle(b), Mesh::VertexHandle(c));
  mesh.update_normals();
  write_mesh(mesh, args[0], false);
  return 0;
}

GV_TESTGEN("limbs", "OUT.ply [LEVEL [LENGTH]]", run);

} // namespace
} // namespace gv::testgen
