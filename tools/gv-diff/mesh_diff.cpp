// Meshes are compared as surfaces (Metro's symmetric distance, Cignoni et al. 1998): points of each mesh
// — its vertices and points sampled on its faces, so that a coarse mesh's large triangles count — are
// measured against the other's surface, both ways. The PSNR is the one of Hoppe's geometry-image papers,
// 20·log10(diagonal / RMS) with the reference's bounding-box diagonal.
#include "libshared/mesh_arrays.h"
#include "libshared/point_mesh_distance.h"
#include "libshared/stats.h"
#include "tools/gv-diff/grade.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv {
namespace {

// The vertices, then `count` points spread over the faces in proportion to area: stratified along the
// faces' cumulative area, placed inside each face by the R2 low-discrepancy sequence. No random numbers,
// so the same mesh always gives the same points.
Eigen::MatrixX3d sample_points(const MeshArrays& mesh, long count) {
  const long faces = mesh.F.rows();
  std::vector<double> cumulative(static_cast<std::size_t>(faces));
  double total = 0;
  for (long f = 0; f < faces; ++f) {
    Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[static_cast<std::size_t>(f)] = total;
  }
  if (!(total > 0)) count = 0;
  Eigen::MatrixX3d points(mesh.V.rows() + count, 3);
  points.topRows(mesh.V.rows()) = mesh.V;
  const double g1 = 0.7548776662466927, g2 = 0.5698402909980532; // 1/φ₂ and 1/φ₂², φ₂ the plastic number
  for (long j = 0; j < count; ++j) {
    double target = (static_cast<double>(j) + 0.5) / static_cast<double>(count) * total;
    auto f = std::min<long>(faces - 1, std::upper_bound(cumulative.begin(), cumulative.end(), target) -
                                           cumulative.begin());
    double s = std::fmod(0.5 + g1 * static_cast<double>(j), 1.0), t = std::fmod(0.5 + g2 * static_cast<double>(j), 1.0);
    if (s + t > 1) s = 1 - s, t = 1 - t;
    Eigen::RowVector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    points.row(mesh.V.rows() + j) = a + s * (b - a) + t * (c - a);
  }
  return points;
}

struct OneSided {
  double rms = 0, mean = 0, max = 0;
  long points = 0;
};

// Sums in index order so that the figures do not depend on how the queries were spread over threads.
OneSided one_sided(const Eigen::MatrixX3d& points, const PointMeshDistance& surface) {
  OneSided d;
  d.points = points.rows();
  if (d.points == 0) return d;
  double sum = 0, sum2 = 0;
  for (const auto& c : surface.closest(points)) {
    double distance = std::sqrt(c.squared_distance);
    sum += distance;
    sum2 += c.squared_distance;
    d.max = std::max(d.max, distance);
  }
  d.mean = sum / static_cast<double>(d.points);
  d.rms = std::sqrt(sum2 / static_cast<double>(d.points));
  return d;
}

nlohmann::ordered_json to_json(const OneSided& d) {
  return {{"points", d.points}, {"rms", d.rms}, {"mean", d.mean}, {"max", d.max}};
}

// The largest per-vertex distance between two properties of the same vertices, if both meshes have it.
// The largest per-vertex distance between two meshes' arrays of one attribute (S or M), when both have it.
std::optional<double> attribute_max(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b) {
  if (a.rows() == 0 || b.rows() == 0) return std::nullopt;
  double max = 0;
  for (Eigen::Index v = 0; v < a.rows(); ++v) max = std::max(max, Eigen::Vector3d((a.row(v) - b.row(v)).transpose()).norm());
  return max;
}

double diagonal(const Eigen::MatrixX3d& V) {
  if (V.rows() == 0) return 0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

} // namespace

DiffResult diff_meshes(const Mesh& a, const Mesh& b, const DiffOptions& given) {
  const DiffOptions options = effective(given);
  DiffResult result;
  auto& figures = result.figures;
  figures["kind"] = "mesh";
  MeshArrays A = mesh_arrays(a), B = mesh_arrays(b);
  if (A.V.rows() != B.V.rows()) figures["vertices"] = {A.V.rows(), B.V.rows()};
  if (A.F.rows() != B.F.rows()) figures["faces"] = {A.F.rows(), B.F.rows()};
  if (A.F.rows() == 0 || B.F.rows() == 0)
    return not_comparable(figures, std::string(A.F.rows() == 0 ? "A" : "B") + " has no faces");

  Grader grader(result.grade);
  const double diag = diagonal(A.V);
  figures["diagonal"] = diag;
  const bool same_connectivity = A.V.rows() == B.V.rows() && A.F == B.F;
  double vertex_max = std::numeric_limits<double>::infinity();
  if (same_connectivity) vertex_max = A.V.rows() == 0 ? 0 : (A.V - B.V).rowwise().norm().maxCoeff();

  // Moving every vertex by at most vertex_max moves every surface point by at most that much, so identical
  // positions need no distance queries.
  OneSided ab, ba;
  if (vertex_max > 0) {
    Timer timer("distance");
    long samples_a = options.samples < 0 ? A.F.rows() : options.samples;
    long samples_b = options.samples < 0 ? B.F.rows() : options.samples;
    ab = one_sided(sample_points(A, samples_a), PointMeshDistance(B.V, B.F));
    ba = one_sided(sample_points(B, samples_b), PointMeshDistance(A.V, A.F));
  } else {
    ab.points = A.V.rows();
    ba.points = B.V.rows();
  }
  const double rms = std::max(ab.rms, ba.rms), hausdorff = std::max(ab.max, ba.max);
  const double psnr = rms > 0 ? 20 * std::log10(diag / rms) : std::numeric_limits<double>::infinity();
  auto percent = [&](double x) { return diag > 0 ? 100 * x / diag : 0.0; };
  figures["rms"] = rms;
  figures["mean"] = std::max(ab.mean, ba.mean);
  figures["hausdorff"] = hausdorff;
  figures["rms_percent"] = percent(rms);
  figures["hausdorff_percent"] = percent(hausdorff);
  figures["psnr"] = psnr;
  figures["a_to_b"] = to_json(ab);
  figures["b_to_a"] = to_json(ba);
  grader.at_most(hausdorff, options.distance);
  grader.at_most(rms, options.rms);
  grader.at_least(psnr, options.psnr);

  // Reported, not graded: a vertex that slides along the surface has moved without changing the surface.
  if (same_connectivity) figures["vertex_max"] = vertex_max;
  if (A.V.rows() == B.V.rows()) {
    struct Attribute {
      const char* name;
      const Eigen::MatrixX3d &a, &b;
    };
    for (const Attribute& x : {Attribute{kSphereProperty, A.S, B.S}, Attribute{kMaterialProperty, A.M, B.M}}) {
      if (auto max = attribute_max(x.a, x.b)) {
        figures[std::string(x.name) + "_max"] = *max;
        grader.at_most(*max, options.distance);
      }
    }
  }
  figures["result"] = grade_name(result.grade);
  return result;
}

} // namespace gv
