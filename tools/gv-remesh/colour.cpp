#include "tools/gv-remesh/colour.h"

#include "libshared/camera_colour.h"
#include "libshared/mirror_sync.h"
#include "libshared/octahedral.h"
#include "tools/gv-remesh/colour_fill.h"

namespace gv::remesh {

long colour_from_cameras(GeometryImage& image, const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images,
                         int exclude) {
  const int N = image.size;
  const long pixels = static_cast<long>(N) * N;
  Eigen::MatrixX3d V(pixels, 3), normals(pixels, 3);
  for (long i = 0; i < pixels; ++i) {
    V.row(i) = image.position[static_cast<std::size_t>(i)].cast<double>().transpose();
    normals.row(i) = image.normal[static_cast<std::size_t>(i)].cast<double>().transpose();
  }
  auto triangles = octahedral_triangles(N);
  Eigen::MatrixX3i F(static_cast<long>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    F.row(static_cast<long>(t)) << triangles[t][0], triangles[t][1], triangles[t][2];
  CameraColourOptions options;
  options.exclude = exclude;
  CameraColour seen = camera_colour(cameras, images, V, F, V, normals, options);
  // Mirrored pixels are one point: each takes what its representative saw.
  mirror_sync(seen.colour, N);
  mirror_sync(seen.seen, N);
  long count = 0;
  for (unsigned char s : seen.seen) count += s ? 1 : 0;
  fill_unseen(seen.colour, seen.seen, N);
  image.colour = std::move(seen.colour);
  return count;
}

} // namespace gv::remesh
