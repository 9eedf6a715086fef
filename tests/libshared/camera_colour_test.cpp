// Colour from the cameras on an analytic scene: a sphere painted with a smooth colour field, and a small
// red ball between it and camera 0. The images are ray-cast here, exactly; the mesh the depth buffers
// see is a fine latitude-longitude tessellation of both balls.
#include "libshared/camera_colour.h"
#include "libshared/error.h"
#include "libshared/visibility.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace {

const Eigen::Vector3d kCentre(0, 0, 1);
const double kRadius = 0.5;
const Eigen::Vector3d kBallColour(0.9, 0.1, 0.1);
const double kBallRadius = 0.12;

Eigen::Vector3d paint(const Eigen::Vector3d& x) {
  return {0.5 + 0.35 * std::sin(3 * x.x()), 0.5 + 0.35 * std::cos(2 * x.y()), 0.5 + 0.35 * std::sin(2.5 * x.z())};
}

// A camera on a ring of radius 3 at height 1.2, looking at kCentre.
gv::Camera ring_camera(int i, int n) {
  gv::Camera c;
  c.name = "cam" + std::to_string(i);
  c.width = 200, c.height = 160;
  c.K << 260, 0, 99.5, 0, 260, 79.5, 0, 0, 1;
  const double a = 2 * std::numbers::pi * i / n;
  const Eigen::Vector3d centre(3 * std::cos(a), 3 * std::sin(a), 1.2);
  const Eigen::Vector3d forward = (kCentre - centre).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  c.R.row(0) = right.transpose(), c.R.row(1) = down.transpose(), c.R.row(2) = forward.transpose();
  c.t = -c.R * centre;
  return c;
}

// The occluding ball sits on the line from camera 0 to the sphere's nearest point.
Eigen::Vector3d ball_centre(const gv::Camera& camera0) {
  const Eigen::Vector3d towards = (camera0.centre() - kCentre).normalized();
  return kCentre + (kRadius + 0.6) * towards;
}

// Nearest hit of a ray with a sphere, +inf when it misses.
double hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

// 4×4 supersampled ray casting, so that edges are antialiased like a real camera's.
cv::Mat render(const gv::Camera& camera, const Eigen::Vector3d& ball) {
  cv::Mat image(camera.height, camera.width, CV_8UC3, cv::Scalar(20, 30, 40));
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int s = 0; s < 16; ++s) {
        const Eigen::Vector2d p(x - 0.375 + 0.25 * (s % 4), y - 0.375 + 0.25 * (s / 4));
        const Eigen::Vector3d o = camera.centre(), d = camera.ray(p);
        const double t_sphere = hit(o, d, kCentre, kRadius), t_ball = hit(o, d, ball, kBallRadius);
        if (t_ball < t_sphere) sum += kBallColour;
        else if (std::isfinite(t_sphere)) sum += paint(o + t_sphere * d);
        else sum += Eigen::Vector3d(40, 30, 20) / 255;
      }
      const Eigen::Vector3d rgb = 255 * sum / 16;
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<unsigned char>(std::lround(rgb.z())),
                                            static_cast<unsigned char>(std::lround(rgb.y())),
                                            static_cast<unsigned char>(std::lround(rgb.x())));
    }
  return image;
}

// A latitude-longitude sphere appended to V, F.
void add_sphere(const Eigen::Vector3d& c, double r, int rings, std::vector<Eigen::Vector3d>& V,
                std::vector<Eigen::Vector3i>& F) {
  const int base = static_cast<int>(V.size()), segments = 2 * rings;
  V.push_back(c + r * Eigen::Vector3d::UnitZ());
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = std::numbers::pi * i / rings, phi = 2 * std::numbers::pi * j / segments;
      V.push_back(c + r * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  V.push_back(c - r * Eigen::Vector3d::UnitZ());
  const int south = static_cast<int>(V.size()) - 1;
  auto at = [&](int i, int j) { return base + 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    F.emplace_back(base, at(1, j), at(1, j + 1));
    F.emplace_back(south, at(rings - 1, j + 1), at(rings - 1, j));
    for (int i = 1; i + 1 < rings; ++i) {
      F.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      F.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

struct Scene {
  std::vector<gv::Camera> cameras;
  std::vector<cv::Mat> images;
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  Eigen::MatrixX3d Q, N; // the big sphere's vertices and normals
  Eigen::Vector3d ball;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene s;
    for (int i = 0; i < 6; ++i) s.cameras.push_back(ring_camera(i, 6));
    s.ball = ball_centre(s.cameras[0]);
    for (const auto& c : s.cameras) s.images.push_back(render(c, s.ball));
    std::vector<Eigen::Vector3d> v;
    std::vector<Eigen::Vector3i> f;
    add_sphere(kCentre, kRadius, 48, v, f);
    const std::size_t sphere_vertices = v.size();
    add_sphere(s.ball, kBallRadius, 16, v, f);
    s.V.resize(static_cast<Eigen::Index>(v.size()), 3);
    for (std::size_t i = 0; i < v.size(); ++i) s.V.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
    s.F.resize(static_cast<Eigen::Index>(f.size()), 3);
    for (std::size_t i = 0; i < f.size(); ++i) s.F.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
    s.Q = s.V.topRows(static_cast<Eigen::Index>(sphere_vertices));
    s.N = (s.Q.rowwise() - kCentre.transpose()) / kRadius;
    return s;
  }();
  return s;
}

// The point of the sphere that faces camera 0, hidden from it by the ball.
Eigen::Vector3d hidden_point() {
  return kCentre + kRadius * (scene().cameras[0].centre() - kCentre).normalized();
}

TEST(Visibility, BallHidesTheSphereFromCameraZeroOnly) {
  const Scene& s = scene();
  const Eigen::Vector3d x = hidden_point();
  gv::Visibility zero(s.cameras[0], s.V, s.F), one(s.cameras[1], s.V, s.F), three(s.cameras[3], s.V, s.F);
  EXPECT_FALSE(zero.visible(x, 0.01));
  EXPECT_TRUE(one.visible(x, 0.01));
  EXPECT_FALSE(three.visible(x, 0.01)); // the far side of the sphere
  // The depth buffer holds the ball's near side where the point projects.
  const Eigen::Vector2d p = s.cameras[0].project(x);
  const double ball_depth = s.cameras[0].to_camera(s.ball).z() - kBallRadius;
  EXPECT_NEAR(zero.depth(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))), ball_depth, 0.005);
}

TEST(CameraColour, RecoversThePaintedColours) {
  const Scene& s = scene();
  gv::CameraColour out = gv::camera_colour(s.cameras, s.images, s.V, s.F, s.Q, s.N);
  std::vector<double> errors;
  for (Eigen::Index i = 0; i < s.Q.rows(); ++i) {
    const Eigen::Vector3d x = s.Q.row(i).transpose(), n = s.N.row(i).transpose();
    // Only views at grazing angles see the poles: their pixels blend the backdrop in, whatever the
    // weights. The test asks for the colours of points that some camera sees well.
    double best = 0;
    for (const auto& c : s.cameras) best = std::max(best, n.dot((c.centre() - x).normalized()));
    if (best < 0.3) continue;
    if (!out.seen[static_cast<std::size_t>(i)]) {
      errors.push_back(1);
      continue;
    }
    errors.push_back((out.colour[static_cast<std::size_t>(i)].cast<double>() - paint(x)).cwiseAbs().maxCoeff());
  }
  ASSERT_GT(errors.size(), static_cast<std::size_t>(s.Q.rows()) * 6 / 10);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
  EXPECT_LT(median, 0.01);
  EXPECT_LT(p95, 0.04);
}

TEST(CameraColour, OccludedPointTakesNoColourFromTheOccludingCamera) {
  const Scene& s = scene();
  const Eigen::Vector3d x = hidden_point();
  Eigen::MatrixX3d Q(1, 3), N(1, 3);
  Q.row(0) = x.transpose();
  N.row(0) = (x - kCentre).normalized().transpose();
  gv::CameraColour out = gv::camera_colour(s.cameras, s.images, s.V, s.F, Q, N);
  ASSERT_TRUE(out.seen[0]);
  EXPECT_LT((out.colour[0].cast<double>() - paint(x)).cwiseAbs().maxCoeff(), 0.02);
}

TEST(CameraColour, ExcludedCameraIsNotUsed) {
  const Scene& s = scene();
  std::vector<cv::Mat> green = s.images;
  green[2] = cv::Mat(green[2].size(), CV_8UC3, cv::Scalar(0, 255, 0));
  gv::CameraColourOptions options;
  options.exclude = 2;
  const gv::CameraColour without = gv::camera_colour(s.cameras, green, s.V, s.F, s.Q, s.N, options);
  const gv::CameraColour reference = gv::camera_colour(s.cameras, s.images, s.V, s.F, s.Q, s.N, options);
  const gv::CameraColour with = gv::camera_colour(s.cameras, green, s.V, s.F, s.Q, s.N);
  long changed = 0;
  for (std::size_t k = 0; k < without.colour.size(); ++k) {
    EXPECT_EQ(without.seen[k], reference.seen[k]);
    EXPECT_TRUE(without.colour[k] == reference.colour[k]);
    changed += !(with.colour[k] == reference.colour[k]);
  }
  EXPECT_GT(changed, s.Q.rows() / 10); // camera 2 does colour a good part of the sphere when it is used
}

TEST(CameraColour, PointsNoCameraSeesAreMarked) {
  const Scene& s = scene();
  Eigen::MatrixX3d Q(1, 3), N(1, 3);
  Q.row(0) = (kCentre - kRadius * Eigen::Vector3d::UnitZ()).transpose(); // the bottom: every camera is above
  N.row(0) = -Eigen::Vector3d::UnitZ().transpose();
  gv::CameraColour out = gv::camera_colour(s.cameras, s.images, s.V, s.F, Q, N);
  EXPECT_FALSE(out.seen[0]);
  EXPECT_TRUE(out.colour[0].isZero());
}

TEST(CameraColour, WrongImageSizeIsAnError) {
  const Scene& s = scene();
  std::vector<cv::Mat> images = s.images;
  images[1] = cv::Mat(10, 10, CV_8UC3);
  EXPECT_THROW(gv::camera_colour(s.cameras, images, s.V, s.F, s.Q, s.N), gv::Error);
  images.pop_back();
  EXPECT_THROW(gv::camera_colour(s.cameras, images, s.V, s.F, s.Q, s.N), std::invalid_argument);
}

} // namespace
