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
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : points) p.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      points.push_back((points[a] + points[b]).normalized());
      return midpoints[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (auto [a, b, c] : faces) {
      int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    faces = finer;
  }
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
