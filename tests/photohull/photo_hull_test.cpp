// The photo hull of an analytic scene: two balls side by side, painted with a 3D checker of random
// colours and ray-cast exactly into a ring of cameras. Their visual hull holds a phantom bridge in the
// saddle between them that no silhouette can remove; the colours can.
#include "libshared/visual_hull.h"
#include "tools/gv-photohull/photo_hull.h"

#include "libshared/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace {

struct Ball {
  Eigen::Vector3d centre;
  double radius;
};
const Ball kBalls[2] = {{{-0.22, 0, 1}, 0.25}, {{0.22, 0, 1}, 0.25}};
// Colour that varies over decimetres: a view of the true surface from any side sees nearly the same
// colour within a 2 cm voxel, while the phantom's voxels, centimetres off the surface, see points far
// apart in different views.
Eigen::Vector3d paint(const Eigen::Vector3d& x) {
  return {0.5 + 0.4 * std::sin(14 * x.x() + 3 * x.z()), 0.5 + 0.4 * std::sin(14 * x.y() + 1), 0.5 + 0.4 * std::cos(11 * x.z())};
}

gv::Camera ring_camera(int i, int n, double height) {
  gv::Camera c;
  c.name = "cam" + std::to_string(i);
  c.width = 200, c.height = 160;
  c.K << 320, 0, 99.5, 0, 320, 79.5, 0, 0, 1;
  const double a = 2 * std::numbers::pi * (i + 0.5) / n;
  const Eigen::Vector3d target(0, 0, 1), centre(3 * std::cos(a), 3 * std::sin(a), height);
  const Eigen::Vector3d forward = (target - centre).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  c.R.row(0) = right.transpose(), c.R.row(1) = forward.cross(right).transpose(), c.R.row(2) = forward.transpose();
  c.t = -c.R * centre;
  return c;
}

double distance_to_surface(const Eigen::Vector3d& x) {
  return std::min((x - kBalls[0].centre).norm() - kBalls[0].radius, (x - kBalls[1].centre).norm() - kBalls[1].radius);
}

double hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Ball& ball) {
  const Eigen::Vector3d oc = o - ball.centre;
  const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - ball.radius * ball.radius);
  if (disc < 0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

// Image and mask of one camera, 2×2 supersampled.
void render(const gv::Camera& camera, cv::Mat& image, cv::Mat& mask) {
  image.create(camera.height, camera.width, CV_8UC3);
  mask.create(camera.height, camera.width, CV_8UC1);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int covered = 0;
      for (int s = 0; s < 4; ++s) {
        const Eigen::Vector2d p(x - 0.25 + 0.5 * (s % 2), y - 0.25 + 0.5 * (s / 2));
        const Eigen::Vector3d o = camera.centre(), d = camera.ray(p);
        const double t = std::min(hit(o, d, kBalls[0]), hit(o, d, kBalls[1]));
        if (std::isfinite(t)) sum += paint(o + t * d), ++covered;
        else sum += Eigen::Vector3d(0.1, 0.1, 0.6);
      }
      const Eigen::Vector3d rgb = 255 * sum / 4;
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<unsigned char>(std::lround(rgb.z())),
                                            static_cast<unsigned char>(std::lround(rgb.y())),
                                            static_cast<unsigned char>(std::lround(rgb.x())));
      mask.at<unsigned char>(y, x) = covered >= 2 ? 255 : 0;
    }
}

struct Scene {
  std::vector<gv::Camera> cameras;
  std::vector<cv::Mat> images, masks;
  gv::VoxelGrid hull;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene s;
    for (int i = 0; i < 8; ++i) s.cameras.push_back(ring_camera(i, 8, i % 2 ? 1.0 : 1.8));
    for (const auto& c : s.cameras) {
      cv::Mat image, mask;
      render(c, image, mask);
      s.images.push_back(image);
      s.masks.push_back(mask);
    }
    gv::HullOptions options;
    options.voxel = 0.02;
    s.hull = gv::visual_hull(s.cameras, s.masks, options);
    return s;
  }();
  return s;
}

// Mean distance of the occupied voxels that touch empty space, to the true surface.
double surface_error(const gv::VoxelGrid& g) {
  double sum = 0;
  long n = 0;
  for (int z = 1; z + 1 < g.dims.z(); ++z)
    for (int y = 1; y + 1 < g.dims.y(); ++y)
      for (int x = 1; x + 1 < g.dims.x(); ++x) {
        if (g.value[g.index(x, y, z)] < 0.5f) continue;
        bool surface = false;
        for (int k = 0; k < 6; ++k) {
          const int d = k % 2 ? 1 : -1;
          surface |= g.value[g.index(x + (k / 2 == 0) * d, y + (k / 2 == 1) * d, z + (k / 2 == 2) * d)] < 0.5f;
        }
        if (!surface) continue;
        sum += std::abs(distance_to_surface(g.centre(x, y, z)));
        ++n;
      }
  return sum / static_cast<double>(n);
}

// Voxels of the hull carved deeper than 1.5 voxels inside the true surface, and the share of the
// phantom's voxels (more than 2 voxels outside it) carved.
struct Carving {
  long inside = 0;
  double phantom = 0;
};
Carving carving(const gv::VoxelGrid& hull, const gv::VoxelGrid& photo) {
  Carving out;
  long phantom = 0, phantom_carved = 0;
  for (std::size_t i = 0; i < hull.value.size(); ++i) {
    if (hull.value[i] < 0.5f) continue;
    const auto nx = static_cast<std::size_t>(hull.dims.x()), ny = static_cast<std::size_t>(hull.dims.y());
    const Eigen::Vector3d x =
        hull.centre(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny)));
    const double d = distance_to_surface(x);
    const bool carved = photo.value[i] < 0.5f;
    out.inside += carved && d < -1.5 * hull.voxel;
    if (d > 2 * hull.voxel) ++phantom, phantom_carved += carved;
  }
  out.phantom = static_cast<double>(phantom_carved) / static_cast<double>(phantom);
  return out;
}

TEST(PhotoHull, CarvesThePhantomBetweenTheBallsAndNothingInside) {
  const Scene& s = scene();
  gv::PhotoHull photo = gv::photo_hull(s.cameras, s.images, s.masks, s.hull, {});
  EXPECT_TRUE(photo.converged);
  EXPECT_GT(photo.carved, 0);
  const Carving c = carving(s.hull, photo.grid);
  EXPECT_EQ(c.inside, 0);
  EXPECT_GT(c.phantom, 0.5);
  EXPECT_LT(surface_error(photo.grid), surface_error(s.hull));
}

// Real cameras differ in gain: here by up to ±8 % per channel. At a fixed threshold the views of the
// true surface disagree by more than it, the carving breaks through and eats the balls; the threshold
// raised to a multiple of the surface's median disagreement carves the phantom and nothing inside.
TEST(PhotoHull, UnequalCamerasRaiseTheThreshold) {
  const Scene& s = scene();
  std::vector<cv::Mat> images;
  for (std::size_t c = 0; c < s.images.size(); ++c) {
    const double g = 0.08 * std::sin(2.1 * static_cast<double>(c) + 0.3);
    cv::Mat scaled;
    cv::multiply(s.images[c], cv::Scalar(1 + g, 1 - g, 1 + 0.5 * g), scaled);
    images.push_back(scaled);
  }
  gv::PhotoHullOptions fixed;
  fixed.relative = 0;
  const gv::PhotoHull naive = gv::photo_hull(s.cameras, images, s.masks, s.hull, fixed);
  const gv::PhotoHull photo = gv::photo_hull(s.cameras, images, s.masks, s.hull, {});
  const Carving a = carving(s.hull, naive.grid), b = carving(s.hull, photo.grid);
  std::printf("fixed threshold %.1f: %ld voxels carved inside, %.2f of the phantom; relative %.1f: %ld, %.2f\n",
              naive.threshold, a.inside, a.phantom, photo.threshold, b.inside, b.phantom);
  EXPECT_GT(a.inside, 0);
  EXPECT_GT(photo.threshold, naive.threshold);
  EXPECT_EQ(b.inside, 0);
  EXPECT_GT(b.phantom, 0.5);
}

TEST(PhotoHull, KeepsOccupancyAndColoursTheSurface) {
  const Scene& s = scene();
  gv::PhotoHull photo = gv::photo_hull(s.cameras, s.images, s.masks, s.hull, {});
  ASSERT_EQ(photo.colour.size(), photo.grid.value.size());
  long coloured = 0;
  for (std::size_t i = 0; i < photo.grid.value.size(); ++i) {
    if (photo.grid.value[i] >= 0.5f) {
      EXPECT_EQ(photo.grid.value[i], s.hull.value[i]);
    }
    coloured += !photo.colour[i].isZero();
  }
  EXPECT_GT(coloured, photo.surface / 2);
  EXPECT_LE(coloured, photo.surface);
}

TEST(PhotoHull, HighThresholdCarvesNothingAndFewViewsAreNeverJudged) {
  const Scene& s = scene();
  gv::PhotoHullOptions lenient;
  lenient.threshold = 1000;
  EXPECT_EQ(gv::photo_hull(s.cameras, s.images, s.masks, s.hull, lenient).carved, 0);
  gv::PhotoHullOptions blind;
  blind.threshold = 0;
  blind.min_views = 9;
  EXPECT_EQ(gv::photo_hull(s.cameras, s.images, s.masks, s.hull, blind).carved, 0);
}

TEST(PhotoHull, IterationBoundStops) {
  const Scene& s = scene();
  gv::PhotoHullOptions once;
  once.max_iterations = 1;
  gv::PhotoHull photo = gv::photo_hull(s.cameras, s.images, s.masks, s.hull, once);
  EXPECT_EQ(photo.iterations, 1);
  EXPECT_FALSE(photo.converged);
}

TEST(PhotoHull, HullOfAnotherSceneIsAnError) {
  const Scene& s = scene();
  gv::VoxelGrid moved = s.hull;
  moved.origin += Eigen::Vector3d(1.5, 0, 0);
  EXPECT_THROW(gv::photo_hull(s.cameras, s.images, s.masks, moved, {}), gv::Error);
  gv::VoxelGrid empty = s.hull;
  std::fill(empty.value.begin(), empty.value.end(), 0.0f);
  EXPECT_THROW(gv::photo_hull(s.cameras, s.images, s.masks, empty, {}), gv::Error);
  std::vector<cv::Mat> small = s.masks;
  small[3] = cv::Mat(10, 10, CV_8UC1, cv::Scalar(255));
  EXPECT_THROW(gv::photo_hull(s.cameras, s.images, small, s.hull, {}), gv::Error);
}

} // namespace
