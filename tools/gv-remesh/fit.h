#pragma once
// The geometry image's positions fitted to the mesh by least squares, beyond the paper's point sampling.
// A sampled pixel lies on the mesh, so the image's piecewise-linear surface cuts a chord inside every
// convex bend (all its error on one side) and misses the detail between pixels. The fit treats the pixel
// positions P as unknowns and the mesh as data: dense samples x of the mesh (its vertices and
// area-weighted points on its faces), each with its sphere point through the map's barycentric
// coordinates, fall into one triangle of the image's grid on the sphere, with weights b there; then
//
//   minimise Σ w ‖Σ_i b_i P_i − x‖² + λ Σ_edges ‖(P_i − P_j) − (P₀_i − P₀_j)‖²
//
// (w: the surface area a sample stands for; P₀: the sampled positions). The membrane term keeps pixels
// that few samples see where sampling put them. Mirrored border pixels are one unknown (OctahedralGrid),
// so the border identities hold exactly. Conjugate gradients from P₀, one solve per coordinate.
#include "formats/geometry_image.h"

#include <Eigen/Core>

#include <vector>

namespace gv::remesh {

struct SphericalMesh; // remesh.h

struct FitOptions {
  // λ relative to the mesh's area per image vertex: the membrane's weight against the samples'.
  double lambda = 0.2;
  // Face samples per image vertex over the whole mesh (each face has at least one).
  double samples_per_pixel = 2;
  int max_iterations = 200;
  double tolerance = 1e-6; // CG's relative residual, of the displacement from P₀
};

struct FitReport {
  long samples = 0;
  int iterations = 0; // the most of the three coordinates' solves
  long flipped = 0;    // image triangles the solve turned over (against the sampled image's normal)
  long moved_back = 0; // vertices moved back towards their sampled positions until none is turned over
};

// Moves image.position (N×N, sampled at `direction`, one unit direction per pixel as resample takes
// them) to the fit, with no image triangle turned over against the sampled image; normals and colours
// are left as sampled, and so is everything when the mesh has no area.
FitReport fit_positions(const SphericalMesh& mesh, const std::vector<Eigen::Vector3d>& direction, GeometryImage& image,
                        const FitOptions& options);

// Image triangles (the file's triangulation, mirrored pixels merged) whose normal points against the
// same triangle's normal in `reference`, an image of the same size.
long flipped_triangles(const GeometryImage& reference, const GeometryImage& image);

} // namespace gv::remesh
