#pragma once
// gv-remesh's stage (the paper's §3.3): a spherically parameterized mesh resampled onto the regular
// subdivided octahedron, relaxed to the mesh's sampling density, and unfolded into an octahedral
// geometry image (libshared/octahedral.h).
#include "formats/geometry_image.h"
#include "libshared/mesh.h"
#include "libshared/mesh_arrays.h"
#include "libshared/sphere_locator.h"
#include "tools/gv-remesh/fit.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace gv::remesh {

// The mesh as the sphere algorithms take it (SphereLocator, sphere_embedding, Eq. 1's density: lists of
// directions and triangles, as for the octahedral grids they also index), made from the arrays
// (libshared/mesh_arrays.h) once they are checked: #V positions, unit sphere directions and unit normals,
// #V colours or none, #V material coordinates (gv-synth's truth) or none, #F triangles.
struct SphericalMesh {
  std::vector<Eigen::Vector3d> position, sphere, normal, material;
  std::vector<Eigen::Vector3f> colour;
  std::vector<std::array<int, 3>> faces;
};

// The spherical mesh of arrays read from `path` (S required; C and M taken when they have rows); throws
// gv::Error(path, reason) when there is no S (no "sphere" property), or when S is not an embedding of
// the sphere (a non-unit direction, a folded triangle, a total spherical area other than 4π).
SphericalMesh spherical_mesh(const MeshArrays& mesh, const std::string& path);

// The same from a Mesh (through mesh_arrays), its colours only when `colours`.
SphericalMesh spherical_mesh(const Mesh& mesh, const std::string& path, bool colours);

// The same arrays straight from a mesh file, colours when it has them. A closed, consistently oriented
// face list with normals and the "sphere" property (what gv-sphmap writes) is taken without building an
// OpenMesh mesh, which costs more than the rest of the reading; any other file goes through read_mesh
// and spherical_mesh, so that it is refused with the same reasons.
SphericalMesh read_spherical_mesh(const std::string& path);

struct RemeshOptions {
  int size = 257;            // N: 2^k + 1, or 255 (sampled through the relaxed 257² grid)
  int relax_iterations = 10; // Eq. 3 iterations at each level of the coarse-to-fine schedule
  double relax_step = 0.5;   // fraction of the Laplacian applied per iteration
  // D_0 = (the mesh's Eq. 1 density)^density_power: 1 is the paper's target, 0 a grid of uniform
  // density on the sphere. An isotropic density cannot undo a map's anisotropy: where the map squeezes
  // the surface in one direction only (a crotch, an armpit), drawing samples in by density stretches
  // the grid's triangles across the gap, and the image's surface leaves the mesh there. Measured on the
  // data meshes (gv-diff's PSNR), 0 is best on gv-sphmap's maps, 0.25–0.5 on stretch-optimised ones.
  double density_power = 0;
  // The positions fitted to the mesh by least squares (fit.h) rather than sampled: the paper's image is
  // fit = false.
  bool fit = true;
  FitOptions fitting{};
};

// True for the sizes gv-remesh makes: 2^k + 1 (3 … 4097) and 255.
bool valid_size(int N);

// The unit direction of every pixel of the N×N image (N = options.size): the regular octahedral grid,
// relaxed towards the mesh's density when options.relax_iterations > 0.
std::vector<Eigen::Vector3d> image_directions(const SphericalMesh& mesh, const SphereLocator& locator,
                                              const RemeshOptions& options);

// The geometry image sampled at the given directions (N·N, row by row): at each pixel the position,
// normal, colour and material coordinates (channels M.X M.Y M.Z) interpolated barycentrically in the
// mesh triangle that holds its direction.
GeometryImage resample(const SphericalMesh& mesh, const SphereLocator& locator,
                       const std::vector<Eigen::Vector3d>& direction, int N);

// The geometry image: at each pixel the position, normal and colour (when the mesh has colours)
// interpolated barycentrically in the mesh triangle that holds the pixel's relaxed direction, the
// positions then fitted to the mesh when options.fit is set. Border pixels identified with each other
// hold the same values.
GeometryImage remesh(const SphericalMesh& mesh, const RemeshOptions& options);

// The image's surface as a closed mesh: one vertex per point of the sphere (mirrored border pixels
// merged), the file's triangulation (octahedral_triangles), so that gv-diff can measure it.
Mesh geometry_image_mesh(const GeometryImage& image);

} // namespace gv::remesh
