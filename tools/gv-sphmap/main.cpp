// gv-sphmap MESH -o SPHERE.ply: the mesh with its spherical embedding (the paper's §3.2).
#include "formats/mesh.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/mesh_arrays.h"
#include "libshared/mesh_topology.h"
#include "libshared/stats.h"
#include "tools/gv-sphmap/map_quality.h"
#include "tools/gv-sphmap/repair.h"
#include "tools/gv-sphmap/sphmap.h"

namespace {

struct Options {
  std::string input, output;
  bool sphere_only = false, repair = false;
  int max_hole = 64;
  gv::sphmap::SphmapOptions map;
};

int run(const Options& o) {
  gv::Mesh mesh;
  gv::MeshContents contents;
  {
    gv::Timer timer("read");
    mesh = gv::read_mesh(o.input, &contents);
  }
  if (o.repair) {
    std::string changed = gv::sphmap::repair_mesh(mesh, o.max_hole);
    if (!changed.empty()) gv::warn(o.input + ": repaired: " + changed);
  }
  std::string problem = gv::sphmap::topology_problem(gv::mesh_topology(mesh));
  if (!problem.empty()) throw gv::Error(o.input, problem + (o.repair ? "" : " (try --repair)"));

  std::vector<gv::sphmap::Vec3> sphere;
  {
    gv::Timer timer("map");
    sphere = gv::sphmap::spherical_map(mesh, o.map);
  }
  gv::sphmap::MapQuality q = gv::sphmap::map_quality(mesh, sphere);
  if (!q.embedding.embedding()) throw gv::Error(o.input, "the map " + q.embedding.problem());
  auto& s = gv::stats();
  s["vertices"] = mesh.n_vertices();
  s["faces"] = mesh.n_faces();
  s["flipped"] = q.embedding.folded;
  s["area_ratio"] = q.embedding.coverage;
  s["density_max_over_min"] = q.density_ratio;
  s["density_cv"] = q.density_cv;
  s["l2_stretch"] = q.l2_stretch;
  s["min_spherical_area"] = q.min_area;
  gv::note("flipped " + std::to_string(q.embedding.folded) + ", area/4pi " + std::to_string(q.embedding.coverage) +
           ", density max/min " + std::to_string(q.density_ratio) + ", L2 stretch " +
           std::to_string(q.l2_stretch));

  gv::Timer timer("write");
  if (o.sphere_only) {
    for (auto v : mesh.vertices()) {
      mesh.set_point(v, sphere[v.idx()]);
      mesh.set_normal(v, sphere[v.idx()]);
    }
    gv::write_mesh(mesh, o.output, contents.colours);
    return 0;
  }
  gv::MeshArrays arrays = gv::mesh_arrays(mesh);
  arrays.S.resize(arrays.V.rows(), 3);
  for (Eigen::Index v = 0; v < arrays.S.rows(); ++v) arrays.S.row(v) << sphere[v][0], sphere[v][1], sphere[v][2];
  gv::write_mesh(arrays, o.output, contents.colours);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-sphmap", "Map a closed genus-0 mesh one-to-one onto the unit sphere with a uniform sampling "
                           "density (Praun & Hoppe 2003; Starck et al. Eqs. 1-2).");
  Options o;
  auto& app = cli.app();
  app.add_option("MESH", o.input, "The mesh (.ply .obj .off): closed, manifold, one component, genus 0")
      ->required();
  app.add_option("-o,--output", o.output, "The mesh with its \"sphere\" property (PLY)")->required();
  app.add_flag("--sphere-only", o.sphere_only, "Write the embedding itself: the same faces, vertices on the sphere");
  app.add_flag("--repair", o.repair, "Keep the largest component and close small holes first, saying what changed");
  app.add_option("--max-hole", o.max_hole, "With --repair, close holes of at most this many edges")
      ->capture_default_str()->check(CLI::Range(3, 1000000));
  app.add_option("--growth", o.map.growth, "Optimise the stretch whenever the mesh has grown by this factor")
      ->capture_default_str()->check(CLI::Range(1.01, 100.0));
  app.add_option("--level-sweeps", o.map.level_sweeps, "Stretch sweeps at each of those levels")
      ->capture_default_str()->check(CLI::Range(0, 100000));
  app.add_option("--final-sweeps", o.map.final_sweeps, "Stretch sweeps at full resolution")
      ->capture_default_str()->check(CLI::Range(0, 100000));
  app.add_option("--final-norm", o.map.final_norm, "Of the stretch at full resolution: 2 (L2) or 4 (L4, the worst stretch weighs more)")
      ->capture_default_str()->check(CLI::IsMember({2, 4}));
  app.add_option("--normal-weight", o.map.normal_weight,
                 "Stretch from the turning of the surface normal too, this length over the root of the surface area")
      ->capture_default_str()->check(CLI::Range(0.0, 10.0));
  app.add_option("--density-sweeps", o.map.density_sweeps, "Then sweeps of the density energy (Eq. 2, D0 = 1)")
      ->capture_default_str()->check(CLI::Range(0, 100000));
  app.add_option("--epsilon", o.map.epsilon, "Stop the sweeps once no vertex moves further than this")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  return cli.run(argc, argv, [&] { return run(o); });
}
