#pragma once
// The octahedral layout of a geometry image (Praun & Hoppe 2003), N×N pixels with N = 2^k + 1 (or the
// paper's 255). Pixel (row, col) has (u, v) = (−1 + 2·col/(N−1), −1 + 2·row/(N−1)) in [−1, 1]²; the
// unfolded octahedron puts +Z at the centre, −Z at the four corners and the equator on the inner
// diamond |u| + |v| = 1, with +X towards +u and +Y towards +v. Each border folds onto itself about its
// midpoint: G[0][k] = G[0][N−1−k], G[N−1][k] = G[N−1][N−1−k], G[k][0] = G[N−1−k][0],
// G[k][N−1] = G[N−1−k][N−1], all corners equal.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace gv {

// Unit direction at a (possibly fractional) pixel position.
Eigen::Vector3d octahedral_direction(double row, double col, int N);
// (row, col) of a direction, fractional, inside [0, N−1]².
Eigen::Vector2d octahedral_pixel(const Eigen::Vector3d& direction, int N);

// The pixel that (row, col), up to N−1 pixels outside the image, stands for: a neighbour across a border
// is found by a half-turn about that edge's midpoint (not by reflection or wrap).
std::array<int, 2> octahedral_wrap(int row, int col, int N);

// Index of the pixel that a border pixel is identified with (itself when it is not on the border).
int octahedral_mirror(int index, int N);

// The file's triangulation: 2(N−1)² triangles of pixel indices (row·N + col), each cell split along the
// diagonal parallel to the octahedron edge of its quadrant, counter-clockwise seen from outside when the
// image is a sphere.
std::vector<std::array<int, 3>> octahedral_triangles(int N);

} // namespace gv
