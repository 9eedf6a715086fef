#include "tools/gv-diff/diff.h"

#include "libshared/context.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Vec = OpenMesh::Vec3d;

// The same cube as gv-testgen's: each side its own N×N grid, so every side is flat and the distance
// between two concentric cubes is known exactly.
gv::Mesh cube(double half, int n) {
  gv::Mesh mesh;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Vec normal(0, 0, 0), u(0, 0, 0), v(0, 0, 0);
      normal[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = sign;
      std::vector<gv::Mesh::VertexHandle> grid;
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
          grid.push_back(mesh.add_vertex(half * (normal + (-1 + 2.0 * i / n) * u + (-1 + 2.0 * j / n) * v)));
      auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j * (n + 1) + i)]; };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
          mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
  return mesh;
}

gv::DiffOptions thresholds(double warn, double fail) {
  gv::DiffOptions o;
  o.distance.warn = warn;
  o.distance.fail = fail;
  return o;
}

} // namespace

TEST(DiffMeshes, ConcentricCubesGiveTheKnownDistances) {
  const double d = 1e-3;
  auto r = gv::diff_meshes(cube(1, 4), cube(1 + d, 4), {});
  const auto& f = r.figures;
  // Every point of the inner cube is d from the outer one's parallel side; the outer cube's corners are
  // d·√3 from the inner one's.
  EXPECT_NEAR(f["a_to_b"]["max"].get<double>(), d, 1e-9);
  EXPECT_NEAR(f["a_to_b"]["mean"].get<double>(), d, 1e-9);
  EXPECT_NEAR(f["a_to_b"]["rms"].get<double>(), d, 1e-9);
  EXPECT_NEAR(f["b_to_a"]["max"].get<double>(), d * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(f["hausdorff"].get<double>(), d * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(f["diagonal"].get<double>(), 2 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(f["psnr"].get<double>(), 20 * std::log10(f["diagonal"].get<double>() / f["rms"].get<double>()), 1e-9);
  EXPECT_EQ(f["a_to_b"]["points"].get<long>(), 6 * 25 + 6 * 32);
  EXPECT_EQ(r.grade, gv::Grade::failure); // beyond the default 1e-6
  EXPECT_EQ(f["result"], "failure");
}

TEST(DiffMeshes, IdenticalMeshesAreExactlyTheSame) {
  auto r = gv::diff_meshes(cube(1, 3), cube(1, 3), {});
  EXPECT_EQ(r.grade, gv::Grade::same);
  EXPECT_EQ(r.figures["vertex_max"].get<double>(), 0);
  EXPECT_EQ(r.figures["hausdorff"].get<double>(), 0);
  EXPECT_TRUE(std::isinf(r.figures["psnr"].get<double>()));
  EXPECT_FALSE(r.figures.contains("vertices"));
}

TEST(DiffMeshes, GradesByTheThresholds) {
  // Hausdorff 1e-3·√3 ≈ 1.73e-3.
  EXPECT_EQ(gv::diff_meshes(cube(1, 2), cube(1.001, 2), thresholds(2e-3, 1e-2)).grade, gv::Grade::same);
  EXPECT_EQ(gv::diff_meshes(cube(1, 2), cube(1.001, 2), thresholds(1e-3, 1e-2)).grade, gv::Grade::warning);
  EXPECT_EQ(gv::diff_meshes(cube(1, 2), cube(1.001, 2), thresholds(1e-4, 1e-3)).grade, gv::Grade::failure);
  gv::DiffOptions psnr;
  psnr.psnr.fail = 70;
  psnr.psnr.warn = 80;
  auto r = gv::diff_meshes(cube(1, 2), cube(1.001, 2), psnr); // about 65 dB
  EXPECT_LT(r.figures["psnr"].get<double>(), 70);
  EXPECT_EQ(r.grade, gv::Grade::failure);
  gv::DiffOptions rms;
  rms.rms.warn = 1e-4;
  EXPECT_EQ(gv::diff_meshes(cube(1, 2), cube(1.001, 2), rms).grade, gv::Grade::warning);
}

TEST(DiffMeshes, CoarseAgainstFineCountsTheFaces) {
  auto r = gv::diff_meshes(cube(1, 1), cube(1, 5), {});
  EXPECT_EQ(r.figures["vertices"], nlohmann::ordered_json({24, 216}));
  EXPECT_EQ(r.figures["faces"], nlohmann::ordered_json({12, 300}));
  EXPECT_FALSE(r.figures.contains("vertex_max"));
  EXPECT_NEAR(r.figures["hausdorff"].get<double>(), 0, 1e-12); // the same surface
  EXPECT_EQ(r.grade, gv::Grade::same);
}

TEST(DiffMeshes, AMeshWithoutFacesIsNotComparable) {
  gv::Mesh points;
  points.add_vertex(Vec(0, 0, 0));
  auto r = gv::diff_meshes(cube(1, 1), points, {});
  EXPECT_EQ(r.grade, gv::Grade::not_comparable);
  EXPECT_EQ(r.figures["reason"], "B has no faces");
}

TEST(DiffMeshes, ComparesTheSphereProperty) {
  gv::Mesh a = cube(1, 1), b = cube(1, 1);
  for (gv::Mesh* m : {&a, &b}) {
    OpenMesh::VPropHandleT<Vec> sphere;
    m->add_property(sphere, gv::kSphereProperty);
    for (auto v : m->vertices()) m->property(sphere, v) = m->point(v).normalized();
  }
  OpenMesh::VPropHandleT<Vec> sphere;
  b.get_property_handle(sphere, gv::kSphereProperty);
  b.property(sphere, b.vertex_handle(3)) += Vec(0, 0, 0.25);
  auto r = gv::diff_meshes(a, b, {});
  EXPECT_DOUBLE_EQ(r.figures["sphere_max"].get<double>(), 0.25);
  EXPECT_EQ(r.grade, gv::Grade::failure);
}

TEST(DiffMeshes, FiguresDoNotDependOnTheThreadCount) {
  auto run = [](unsigned threads) {
    gv::Context c;
    c.threads = threads;
    gv::ScopedContext scope(c);
    return gv::diff_meshes(cube(1, 6), cube(1.01, 5), {}).figures.dump();
  };
  EXPECT_EQ(run(1), run(3));
}

TEST(PrintResult, KeyValueLinesAndJson) {
  gv::DiffResult r;
  r.figures["kind"] = "mesh";
  r.figures["vertices"] = {3, 4};
  r.figures["rms"] = 1.5e-7;
  r.figures["psnr"] = std::numeric_limits<double>::infinity();
  r.figures["a_to_b"] = {{"max", 0.25}};
  std::ostringstream text, detailed, json;
  gv::print_result(r, text, false, false);
  EXPECT_EQ(text.str(), "kind: mesh\nvertices: 3 4\nrms: 1.5e-07\npsnr: inf\n");
  gv::print_result(r, detailed, false, true);
  EXPECT_EQ(detailed.str(), "kind: mesh\nvertices: 3 4\nrms: 1.5e-07\npsnr: inf\na_to_b.max: 0.25\n");
  gv::print_result(r, json, true, false);
  EXPECT_EQ(nlohmann::json::parse(json.str())["psnr"], nullptr);
}
