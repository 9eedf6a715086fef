#include "tools/gv-mc/vertex_colour.h"

#include "libshared/camera_colour.h"
#include "libshared/mesh_arrays.h"

#include <algorithm>
#include <cmath>

namespace gv {

long colour_vertices(Mesh& mesh, const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images) {
  const MeshArrays surface = mesh_arrays(mesh);
  CameraColour seen = camera_colour(cameras, images, surface.V, surface.F, surface.V, surface.N);

  // Unseen vertices, ring by ring from the seen ones, in vertex order so the result is deterministic.
  std::vector<unsigned char> known = seen.seen;
  long count = std::count(known.begin(), known.end(), 1);
  for (bool grew = true; grew;) {
    grew = false;
    std::vector<unsigned char> next = known;
    for (auto v : mesh.vertices()) {
      if (known[v.idx()]) continue;
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      int k = 0;
      for (auto w : mesh.vv_range(v))
        if (known[w.idx()]) sum += seen.colour[w.idx()], ++k;
      if (k == 0) continue;
      seen.colour[v.idx()] = sum / static_cast<float>(k);
      next[v.idx()] = 1;
      grew = true;
    }
    known.swap(next);
  }
  for (auto v : mesh.vertices()) {
    const Eigen::Vector3f& c = seen.colour[v.idx()];
    auto byte = [](float x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255)); };
    mesh.set_color(v, Mesh::Color(byte(c[0]), byte(c[1]), byte(c[2])));
  }
  return count;
}

} // namespace gv
