#include "tools/gv-synth/render.h"

#include "libshared/raster.h"
#include "tools/gv-synth/noise.h"
#include "tools/gv-synth/texture.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gv::synth {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Approximately normal with standard deviation 1: the sum of four uniforms, centred and scaled.
double gaussian(std::uint64_t h) {
  double s = 0;
  for (int k = 0; k < 4; ++k) s += unit(h = mix(h));
  return (s - 2) * std::sqrt(3.0);
}

} // namespace

View render_view(const Camera& camera, const Backdrop& backdrop, const Actor& actor, const Mesh& posed,
                 const std::vector<Shadow>& shadows, std::uint64_t noise_seed, int ss) {
  const std::size_t nv = posed.n_vertices();
  std::vector<Vector2d> screen(nv, Vector2d::Zero());
  std::vector<double> depth(nv);
  for (auto v : posed.vertices()) {
    auto q = posed.point(v);
    Vector3d X(q[0], q[1], q[2]);
    std::size_t i = std::size_t(v.idx());
    depth[i] = camera.to_camera(X).z();
    // Sample centres of the supersampled raster sit at its integer coordinates.
    if (depth[i] > 0) screen[i] = (camera.project(X).array() + 0.5) * ss - 0.5;
  }

  std::vector<std::array<int, 3>> corners(posed.n_faces());
  std::vector<bool> drawn(corners.size());
  const Vector3d C = camera.centre();
  const double near = 0.05;
  for (auto f : posed.faces()) {
    auto& c = corners[std::size_t(f.idx())];
    int k = 0;
    for (auto v : posed.fv_range(f)) c[std::size_t(k++)] = v.idx();
    if (depth[std::size_t(c[0])] < near || depth[std::size_t(c[1])] < near || depth[std::size_t(c[2])] < near) continue;
    auto n = posed.normal(f);
    auto p0 = posed.point(Mesh::VertexHandle(c[0]));
    // The skin is closed, so a face turned away is hidden anyway.
    drawn[std::size_t(f.idx())] = Vector3d(n[0], n[1], n[2]).dot(Vector3d(p0[0], p0[1], p0[2]) - C) < 0;
  }
  const Raster r(camera.width * ss, camera.height * ss, std::move(screen), std::move(depth), std::move(corners), drawn);

  OpenMesh::VPropHandleT<OpenMesh::Vec3d> material;
  posed.get_property_handle(material, kMaterialProperty);
  const Vector3d light = Vector3d(0.4, 0.3, 0.85).normalized();
  auto shade = [&](int face, int x, int y) {
    const auto& c = r.corners(face);
    const Vector3d w = r.weights(x, y);
    Vector3d m = Vector3d::Zero(), n = Vector3d::Zero();
    int strongest = 0;
    for (int k = 0; k < 3; ++k) {
      if (w[k] > w[strongest]) strongest = k;
      Mesh::VertexHandle vh(c[std::size_t(k)]);
      auto mk = posed.property(material, vh);
      auto nk = posed.normal(vh);
      m += w[k] * Vector3d(mk[0], mk[1], mk[2]);
      n += w[k] * Vector3d(nk[0], nk[1], nk[2]);
    }
    n.normalize();
    Vector3d albedo_ = albedo(actor, actor.dominant_bone[std::size_t(c[std::size_t(strongest)])], m);
    double lit = 0.32 + 0.12 * (0.5 + 0.5 * n.z()) + 0.6 * std::max(0.0, n.dot(light));
    return Vector3d(albedo_ * lit);
  };

  View view;
  view.image.create(camera.height, camera.width, CV_8UC3);
  view.mask.create(camera.height, camera.width, CV_8UC1);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      Vector3d sum = Vector3d::Zero();
      int hits = 0;
      Vector3d background;
      bool have_background = false;
      for (int sy = 0; sy < ss; ++sy)
        for (int sx = 0; sx < ss; ++sx) {
          int X = x * ss + sx, Y = y * ss + sy;
          int face = r.triangle(X, Y);
          if (face >= 0) {
            sum += shade(face, X, Y);
            ++hits;
            continue;
          }
          if (!have_background) {
            auto bg = backdrop.colour.at<cv::Vec3f>(y, x);
            background = Vector3d(bg[0], bg[1], bg[2]);
            auto at = backdrop.floor.at<cv::Vec2f>(y, x);
            if (!std::isnan(at[0])) {
              double lit = 1;
              for (const auto& s : shadows)
                lit *= 1 - s.darkness * std::exp(-(Vector2d(at[0], at[1]) - s.centre).squaredNorm() / (s.radius * s.radius));
              background *= lit;
            }
            have_background = true;
          }
          sum += background;
        }
      sum /= ss * ss;
      std::uint64_t h = mix(mix(noise_seed, std::uint64_t(y)), std::uint64_t(x));
      auto& px = view.image.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) {
        double value = 255 * sum[k] + 1.5 * gaussian(h + std::uint64_t(k));
        px[2 - k] = static_cast<unsigned char>(std::clamp(std::lround(value), 0L, 255L));
      }
      view.mask.at<unsigned char>(y, x) = 2 * hits >= ss * ss ? 255 : 0;
    }
  return view;
}

} // namespace gv::synth
