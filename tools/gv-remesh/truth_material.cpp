#include "tools/gv-remesh/truth_material.h"

#include "libshared/error.h"
#include "libshared/parallel_for.h"
#include "libshared/point_mesh_distance.h"

#include <Eigen/Dense>

#include <cmath>

namespace gv::remesh {
namespace {

// Barycentric weights of p, a point of triangle a b c (the closest point found on it).
Eigen::Vector3d barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - a, w = p - a;
  const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v), wu = w.dot(u), wv = w.dot(v);
  const double det = uu * vv - uv * uv;
  if (!(det > 1e-30 * uu * vv)) { // a degenerate triangle: the nearer end of its longest edge will do
    double du = (p - b).squaredNorm(), dv = (p - c).squaredNorm(), da = w.squaredNorm();
    return da <= du && da <= dv ? Eigen::Vector3d(1, 0, 0) : du <= dv ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(0, 0, 1);
  }
  const double beta = (vv * wu - uv * wv) / det, gamma = (uu * wv - uv * wu) / det;
  return {1 - beta - gamma, beta, gamma};
}

} // namespace

TruthMaterial material_from_truth(GeometryImage& image, const MeshArrays& truth, const std::string& path, double far) {
  if (truth.M.rows() == 0) throw Error(path, "no \"material\" property (gv-synth's truth meshes have it)");
  if (truth.F.rows() == 0) throw Error(path, "no faces");
  const Eigen::MatrixX3d& V = truth.V;
  PointMeshDistance surface(V, truth.F);

  const std::size_t pixels = image.position.size();
  std::vector<Eigen::Vector3f> material(pixels);
  std::vector<float> distance(pixels);
  parallel_for(pixels, [&](std::size_t i) {
    auto c = surface.closest(Eigen::Vector3d(image.position[i].cast<double>()));
    const Eigen::RowVector3i t = truth.F.row(c.face);
    auto at = [&](int k) { return V.row(t[k]).transpose().eval(); };
    Eigen::Vector3d w = barycentric(c.point, at(0), at(1), at(2));
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const auto x = truth.M.row(t[k]);
      m += w[k] * Eigen::Vector3d(x[0], x[1], x[2]);
    }
    material[i] = m.cast<float>();
    distance[i] = static_cast<float>(std::sqrt(c.squared_distance));
  });
  TruthMaterial report;
  double sum = 0;
  for (float d : distance) {
    if (d > far) ++report.far;
    else sum += d;
  }
  const long near = static_cast<long>(pixels) - report.far;
  report.mean_distance = near > 0 ? sum / double(near) : 0;
  set_vector_channels(image, "M", material);
  image.channels["M.distance"] = std::move(distance);
  return report;
}

} // namespace gv::remesh
