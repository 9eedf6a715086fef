// gv-remesh SPHERE.ply -o FRAME.exr: the spherically parameterized mesh as an octahedral geometry image
// (the paper's §3.3).
#include "formats/geometry_image.h"
#include "formats/mesh.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "libshared/stats.h"
#include "tools/gv-remesh/remesh.h"

namespace {

struct Options {
  std::string input, output, ply;
  gv::remesh::RemeshOptions remesh;
};

int run(const Options& o) {
  if (!gv::remesh::valid_size(o.remesh.size))
    throw gv::UsageError("--size " + std::to_string(o.remesh.size) + ": not 2^k+1 (3 ... 4097) or 255");
  if (o.output.empty() && o.ply.empty()) throw gv::UsageError("nothing to write: give -o or --ply");
  gv::MeshContents contents;
  gv::remesh::SphericalMesh mesh;
  {
    gv::Timer timer("read");
    mesh = gv::remesh::spherical_mesh(gv::read_mesh(o.input, &contents), o.input, contents.colours);
  }
  gv::GeometryImage image = gv::remesh::remesh(mesh, o.remesh);
  auto& s = gv::stats();
  s["vertices"] = mesh.position.size();
  s["faces"] = mesh.faces.size();
  s["size"] = image.size;
  gv::Timer timer("write");
  if (!o.output.empty()) gv::write_geometry_image(image, o.output);
  if (!o.ply.empty()) gv::write_mesh(gv::remesh::geometry_image_mesh(image), o.ply, !image.colour.empty());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-remesh", "Resample a spherically parameterized mesh onto a relaxed subdivided octahedron "
                           "and unfold it into a geometry image (Starck et al. Sec. 3.3, Eq. 3).");
  Options o;
  auto& app = cli.app();
  app.add_option("SPHERE", o.input, "The mesh with its \"sphere\" property (gv-sphmap's output)")->required();
  app.add_option("-o,--output", o.output, "The geometry image (EXR)");
  app.add_option("--ply", o.ply, "Also write the image's surface as a mesh (PLY), mirrored border pixels merged");
  app.add_option("--size", o.remesh.size, "Image size N: 2^k+1, or 255 (sampled through the 257 grid)")
      ->capture_default_str();
  app.add_option("--relax-iterations", o.remesh.relax_iterations,
                 "Iterations of the density-weighted Laplacian (Eq. 3) on the grid")
      ->capture_default_str()->check(CLI::Range(0, 100000));
  app.add_option("--relax-step", o.remesh.relax_step, "Fraction of the Laplacian step taken per iteration")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  return cli.run(argc, argv, [&] { return run(o); });
}
