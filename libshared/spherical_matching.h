#pragma once
// The paper's §4: two surfaces given on the same canonical subdivided octahedron (one vertex per point of
// an M×M octahedral image) are put into correspondence by deforming the source's vertices s_i on the
// sphere until each lies where the target shows the same position, normal and colour:
//
//   E = (1−λ)[E_disparity(W) + E_deform(S, W)] + λ·E_density(S)/T²                      (Eq. 4)
//
// minimised by turns over the fuzzy correspondence W and the vertices S, coarse to fine over the nested
// levels of the subdivision, T the level's mean chord edge. What the paper leaves out and this adds
// (../shared/MATCHING.md): a global rotation first, found by the free energy over rotations spread evenly
// over SO(3); a rest term in the regulariser, so that an exact match is a fixed point; a floor on every
// triangle's area in the kernel clamp, so that no triangle is ever inverted or squashed flat; and
// Gauss–Seidel in four colour classes, so that the result is the same for any thread count.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace gv::match {

struct MatchOptions {
  double lambda = 0.75;    // λ: regularisation against data
  double sigma_x = 0.05;   // σx, world units: the expected position disparity of a correct match
  double sigma_n = 0.5;    // σn: normals, the chord of 30°
  double sigma_c = 50;     // σc, on 0..255 colours
  double epsilon = 1e-4;   // a level ends when no vertex moves further than this on the unit sphere
  int max_iterations = 30; // per level, for the few vertices that oscillate about their optimum (60: 0.1 mm better, twice the time)
  int levels = 0;          // levels matched, the finest ones; 0 = all, from the octahedron
  int yaw_search = 1;      // K hypotheses of the source turned about the vertical (z) by 2πk/K
  int rotations = 512;     // rotations of the global search
  double area_floor = 0.05; // every triangle keeps this fraction of its rest orientation determinant
  bool keep_centroids = false; // compare world positions as they are, not about each surface's centroid
};

// Per vertex of the M×M matching grid (mirrored border pixels merged): positions, unit normals (or none),
// colours in 0..1 (or none).
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> position, normal, colour;
};

struct LevelReport {
  int level = 0, vertices = 0, iterations = 0;
  double max_move = 0;  // of the last iteration
  long flips = 0;       // triangles not positive after the level: zero by construction
  double seconds = 0;
};

struct MatchReport {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); // on the sphere, source → target
  double yaw = 0;                                          // radians about z, applied to the source's data
  double rotation_free_energy = 0;
  double energy = 0;                                       // Eq. 4 at the end, W at its optimum
  std::vector<LevelReport> levels;
  long flips = 0;
};

// The source's vertices deformed onto the target: one unit direction per vertex of the M×M grid, so that
// source vertex i corresponds to the target's surface at s_i (its point of the canonical sphere). `init`,
// when given (one direction per vertex), replaces the rotation search and the coarse levels: only the
// finest `levels` (1 when 0) are matched from it.
std::vector<Eigen::Vector3d> match_spheres(const SurfaceSamples& source, const SurfaceSamples& target, int M,
                                           const MatchOptions& options, MatchReport& report,
                                           const std::vector<Eigen::Vector3d>* init = nullptr);

// Triangles of the M×M grid whose orientation determinant is not positive.
long inverted_triangles(const std::vector<Eigen::Vector3d>& s, int M);

} // namespace gv::match
