#include "libshared/visual_hull.h"

#include "libshared/error.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace {

// A ring of cameras at two heights looking at the centre of a 2 m tall volume, z up.
std::vector<gv::Camera> ring_cameras(int n, int width, int height) {
  std::vector<gv::Camera> cameras;
  for (int i = 0; i < n; ++i) {
    gv::Camera c;
    c.name = "cam" + std::to_string(i);
    c.width = width, c.height = height;
    c.K << 0.9 * width, 0, (width - 1) / 2.0, 0, 0.9 * width, (height - 1) / 2.0, 0, 0, 1;
    double a = 2 * M_PI * i / n;
    Eigen::Vector3d centre(4 * std::cos(a), 4 * std::sin(a), i % 2 ? 2.2 : 0.6);
    Eigen::Vector3d target(0, 0, 1);
    Eigen::Vector3d z = (target - centre).normalized();
    Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Vector3d y = z.cross(x);
    c.R.row(0) = x, c.R.row(1) = y, c.R.row(2) = z;
    c.t = -c.R * centre;
    cameras.push_back(c);
  }
  return cameras;
}

// Exact silhouettes of spheres: a pixel is person when its ray meets one.
struct Ball {
  Eigen::Vector3d centre;
  double radius;
};

cv::Mat silhouette(const gv::Camera& c, const std::vector<Ball>& balls) {
  cv::Mat mask(c.height, c.width, CV_8U, cv::Scalar(0));
  Eigen::Vector3d o = c.centre();
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      Eigen::Vector3d d = c.ray(Eigen::Vector2d(x, y));
      for (const Ball& b : balls) {
        double along = (b.centre - o).dot(d);
        if ((o + along * d - b.centre).norm() < b.radius) mask.at<unsigned char>(y, x) = 255;
      }
    }
  return mask;
}

bool inside(const std::vector<Ball>& balls, const Eigen::Vector3d& p) {
  for (const Ball& b : balls)
    if ((p - b.centre).norm() < b.radius) return true;
  return false;
}

Eigen::Vector3d voxel_centre(const gv::VoxelGrid& g, long i) {
  long x = i % g.dims.x(), y = (i / g.dims.x()) % g.dims.y(), z = i / (static_cast<long>(g.dims.x()) * g.dims.y());
  return g.origin + g.voxel * Eigen::Vector3d(x, y, z);
}

} // namespace

TEST(VisualHull, KeepsEveryTrueVoxelAndLittleElse) {
  std::vector<gv::Camera> cameras = ring_cameras(10, 160, 120);
  std::vector<Ball> balls = {{{0, 0, 1.2}, 0.3}, {{0.45, 0, 0.6}, 0.08}}; // a body and a thin limb
  std::vector<cv::Mat> masks;
  for (const gv::Camera& c : cameras) masks.push_back(silhouette(c, balls));
  gv::HullOptions options;
  options.voxel = 0.02;
  gv::VoxelGrid hull = gv::visual_hull(cameras, masks, options);

  long truth = 0, kept = 0, both = 0, lost = 0;
  for (long i = 0; i < static_cast<long>(hull.value.size()); ++i) {
    Eigen::Vector3d p = voxel_centre(hull, i);
    bool t = inside(balls, p), k = hull.value[i] >= 0.5f;
    truth += t, kept += k, both += t && k;
    // A true voxel more than a voxel inside the surface can never be carved.
    bool deep = inside({{balls[0].centre, balls[0].radius - 2 * options.voxel}}, p);
    lost += deep && !k;
  }
  EXPECT_EQ(lost, 0);
  double iou = static_cast<double>(both) / (truth + kept - both);
  EXPECT_GT(iou, 0.8) << "truth " << truth << " kept " << kept;
  // The thin limb survives.
  EXPECT_TRUE([&] {
    for (long i = 0; i < static_cast<long>(hull.value.size()); ++i)
      if (hull.value[i] >= 0.5f && (voxel_centre(hull, i) - balls[1].centre).norm() < 0.04) return true;
    return false;
  }());
}

TEST(VisualHull, AutomaticBoxHoldsTheObject) {
  std::vector<gv::Camera> cameras = ring_cameras(8, 120, 90);
  std::vector<Ball> balls = {{{0.3, -0.2, 0.9}, 0.25}};
  std::vector<cv::Mat> masks;
  for (const gv::Camera& c : cameras) masks.push_back(silhouette(c, balls));
  Eigen::AlignedBox3d box = gv::silhouette_box(cameras, masks, 0, true);
  ASSERT_FALSE(box.isEmpty());
  EXPECT_TRUE(box.contains(Eigen::AlignedBox3d(balls[0].centre - Eigen::Vector3d::Constant(0.25),
                                               balls[0].centre + Eigen::Vector3d::Constant(0.25))));
  EXPECT_LT(box.sizes().maxCoeff(), 2.0);
}

TEST(VisualHull, MinViewsKeepsALimbThatOneBadMaskCuts) {
  std::vector<gv::Camera> cameras = ring_cameras(10, 160, 120);
  std::vector<Ball> balls = {{{0, 0, 1.2}, 0.3}};
  std::vector<cv::Mat> masks;
  for (const gv::Camera& c : cameras) masks.push_back(silhouette(c, balls));
  masks[3].setTo(0); // one camera lost the person
  gv::HullOptions options;
  options.voxel = 0.04;
  options.box = Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -0.5, 0.7), Eigen::Vector3d(0.5, 0.5, 1.7));
  EXPECT_THROW(gv::visual_hull(cameras, masks, options), gv::Error); // every view must agree: empty
  options.min_views = 9;
  gv::VoxelGrid hull = gv::visual_hull(cameras, masks, options);
  EXPECT_GT(hull.occupied(), 0.8 * 4.0 / 3 * M_PI * std::pow(0.3 / 0.04, 3));
}

TEST(VisualHull, SameResultWhateverTheThreads) {
  std::vector<gv::Camera> cameras = ring_cameras(6, 100, 80);
  std::vector<Ball> balls = {{{0, 0, 1.0}, 0.3}};
  std::vector<cv::Mat> masks;
  for (const gv::Camera& c : cameras) masks.push_back(silhouette(c, balls));
  gv::HullOptions options;
  options.voxel = 0.03;
  gv::VoxelGrid a = gv::visual_hull(cameras, masks, options);
  gv::VoxelGrid b = gv::visual_hull(cameras, masks, options);
  EXPECT_EQ(a.value, b.value);
}

TEST(VisualHull, WrongMaskSizeIsAnError) {
  std::vector<gv::Camera> cameras = ring_cameras(4, 100, 80);
  std::vector<cv::Mat> masks(4, cv::Mat(80, 100, CV_8U, cv::Scalar(255)));
  masks[2] = cv::Mat(10, 10, CV_8U, cv::Scalar(255));
  EXPECT_THROW(gv::visual_hull(cameras, masks, {}), gv::Error);
  masks.pop_back();
  EXPECT_THROW(gv::visual_hull(cameras, masks, {}), gv::Error);
}
