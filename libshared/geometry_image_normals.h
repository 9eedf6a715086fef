#pragma once
// Normals of a geometry image's surface, recomputed from its positions: the geometry video stores no
// normals, and a filter that moves positions needs new ones.
#include <Eigen/Core>

#include <vector>

namespace gv {

// Unit normals (N·N, row-major) of the N×N octahedral geometry image with positions `position`
// (N·N, row-major): at each pixel the area-weighted sum of the normals of the file's triangles
// (octahedral_triangles) around it, gathered across the border from every pixel it is identified with,
// so that mirrored border pixels get the same normal. Where all those triangles are degenerate the
// pixel's octahedral direction stands in.
std::vector<Eigen::Vector3f> geometry_image_normals(const std::vector<Eigen::Vector3f>& position, int N);

} // namespace gv
