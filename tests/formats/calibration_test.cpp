#include "formats/calibration.h"

#include "libshared/error.h"
#include "tests/scratch_dir.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(GV_SOURCE_DIR) / ".." / "shared" / "data";

// A file of `text` in a folder of the test's own.
fs::path write_file(const gv::test::ScratchFolder& scratch, const std::string& name, const std::string& text) {
  std::ofstream(scratch.dir / name, std::ios::binary) << text;
  return scratch.dir / name;
}

// Real calibrations print rotations to a few digits: the reader takes the nearest rotation.
TEST(Calibration, MiddleburyRotationsPrintedToFewDigitsAreMadeOrthonormal) {
  const gv::test::ScratchFolder scratch("calibration-test");
  const std::string par = "1\na.png 800 0 320 0 800 240 0 0 1 0.7071 -0.7071 0 0.7071 0.7071 0 0 0 1 0 0 1\n";
  const gv::Rig middlebury = gv::read_middlebury_par(write_file(scratch, "a_par.txt", par).string());
  const Eigen::Matrix3d& M = middlebury.cameras[0].R;
  EXPECT_LT((M.transpose() * M - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(M.determinant(), 1, 1e-12);
  EXPECT_LT((M - Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-4);
}

// x ~ P·X with P = K[R|t] straight from the numbers of a calibration file.
Eigen::Vector2d apply(const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector3d& X) {
  return (P * X.homogeneous()).hnormalized();
}

std::vector<Eigen::Vector3d> box_points(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> X;
  const int n = 4;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        X.push_back(lo + (hi - lo).cwiseProduct(Eigen::Vector3d(i, j, k) / n));
  return X;
}

void check_middlebury(const std::string& set, const std::string& par, const Eigen::Vector3d& lo,
                      const Eigen::Vector3d& hi) {
  const fs::path file = data / set / par;
  if (!fs::exists(file)) GTEST_SKIP() << "needs " << file << " (../shared/data is not here)";
  const gv::Rig rig = gv::read_middlebury_par(file.string());
  std::ifstream in(file);
  int count;
  in >> count;
  ASSERT_EQ(int(rig.cameras.size()), count);
  for (int i = 0; i < count; ++i) {
    std::string image;
    double v[21];
    in >> image;
    for (double& x : v) in >> x;
    Eigen::Matrix3d K, R;
    Eigen::Vector3d t;
    for (int k = 0; k < 9; ++k) K(k / 3, k % 3) = v[k], R(k / 3, k % 3) = v[9 + k];
    t << v[18], v[19], v[20];
    Eigen::Matrix<double, 3, 4> Rt;
    Rt << R, t;
    const Eigen::Matrix<double, 3, 4> P = K * Rt;
    const gv::Camera& c = rig.cameras[i];
    EXPECT_EQ(c.name + ".png", image);
    EXPECT_EQ(c.width, 640);
    EXPECT_EQ(c.height, 480);
    for (const auto& X : box_points(lo, hi)) EXPECT_LT((c.project(X) - apply(P, X)).norm(), 1e-6);
  }
}

TEST(CalibrationData, MiddleburyDino) {
  check_middlebury("middlebury_dinoSparseRing", "dinoSR_par.txt", {-0.061897, -0.018874, -0.057845},
                   {0.010897, 0.068227, 0.015495});
}

TEST(CalibrationData, MiddleburyTemple) {
  check_middlebury("middlebury_templeSparseRing", "templeSR_par.txt", {-0.073568, 0.021728, -0.012445},
                   {0.028855, 0.181892, 0.062736});
}

TEST(CalibrationData, Tsinghua) {
  const fs::path file = data / "tsinghua_dome_wd2" / "calibParamsI.txt";
  if (!fs::exists(file)) GTEST_SKIP() << "needs " << file << " (../shared/data is not here)";
  const gv::Rig rig = gv::read_tsinghua_calib(file.string());
  ASSERT_EQ(rig.cameras.size(), 20u);
  std::ifstream in(file);
  for (int i = 0; i < 20; ++i) {
    int index;
    Eigen::Matrix3d K;
    double k1, k2;
    Eigen::Matrix<double, 3, 4> Rt;
    in >> index;
    for (int k = 0; k < 9; ++k) in >> K(k / 3, k % 3);
    in >> k1 >> k2;
    for (int k = 0; k < 12; ++k) in >> Rt(k / 4, k % 4);
    const gv::Camera& c = rig.cameras[i];
    EXPECT_EQ(c.name, "cam" + std::string(index < 10 ? "0" : "") + std::to_string(index));
    EXPECT_EQ(c.width, 1024);
    EXPECT_EQ(c.height, 768);
    gv::Camera linear = c;
    linear.dist.setZero();
    for (const auto& X : box_points({-4.5, -8, 18}, {4.5, 10, 29.5})) {
      EXPECT_LT((linear.project(X) - apply(K * Rt, X)).norm(), 1e-6);
      // With the two radial terms, on normalised coordinates, then K with its skew.
      const Eigen::Vector3d x = Rt * X.homogeneous();
      const Eigen::Vector2d n = x.hnormalized();
      const double r2 = n.squaredNorm();
      const Eigen::Vector2d d = n * (1 + k1 * r2 + k2 * r2 * r2);
      EXPECT_LT((c.project(X) - (K * d.homogeneous()).hnormalized()).norm(), 1e-6);
    }
  }
  EXPECT_EQ(rig.units, "dm");
  // Camera 0 looks down at the floor: the ring's normal is some 24° from its −y.
  const double tilt = std::acos(-rig.up.y()) * 180 / M_PI;
  EXPECT_GT(tilt, 15);
  EXPECT_LT(tilt, 35);
  // The feet of the README's hull (y = 8.9 at z = 23.75): below camera 0 by some 10 to 25 dm.
  EXPECT_LT(rig.floor, -10);
  EXPECT_GT(rig.floor, -25);
  EXPECT_NE(rig.comment.find("README"), std::string::npos);
}

TEST(CalibrationData, MitProjectionMatrices) {
  const fs::path dir = data / "mit_vlasic2008_crane_silhouettes" / "calibration";
  if (!fs::exists(dir)) GTEST_SKIP() << "needs " << dir << " (../shared/data is not here)";
  const gv::Rig rig = gv::read_mit_calibration(dir.string());
  ASSERT_EQ(rig.cameras.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const auto P = gv::read_projection_matrix((dir / ("Camera" + std::to_string(i + 1) + ".Pmat.cal")).string());
    const gv::Camera& c = rig.cameras[i];
    EXPECT_EQ(c.width, 1600);
    EXPECT_EQ(c.height, 1200);
    EXPECT_GT(c.K(0, 0), 0);
    EXPECT_GT(c.K(1, 1), 0);
    EXPECT_EQ(c.K(2, 2), 1);
    EXPECT_NEAR(c.R.determinant(), 1, 1e-12);
    // The README: centres at y ≈ 2.74–2.77 m, fx ≈ fy ≈ 1110.
    EXPECT_NEAR(c.centre().y(), 2.755, 0.03);
    EXPECT_NEAR(c.K(0, 0), 1110, 30);
    for (const auto& X : box_points({-1.0, -0.1, -1.3}, {1.6, 2.0, 1.1})) {
      EXPECT_TRUE(c.in_front(X));
      EXPECT_LT((c.project(X) - apply(P, X)).norm(), 1e-6);
    }
  }
  EXPECT_EQ(rig.up, Eigen::Vector3d::UnitY());
}

TEST(Calibration, ProjectionDecompositionOfANegativeMatrix) {
  gv::Camera truth;
  truth.K << 813.1, -0.7, 320.1, 0, 809.98765, 241.3, 0, 0, 1;
  truth.R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  truth.t = Eigen::Vector3d(0.1, std::sqrt(2.0), -3.0 / 11);
  const Eigen::Matrix<double, 3, 4> P = -2.5 * truth.projection();
  const gv::Camera c = gv::camera_from_projection(P, "x", 640, 480, "P");
  EXPECT_LT((c.K - truth.K).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((c.R - truth.R).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((c.t - truth.t).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(gv::camera_from_projection(Eigen::Matrix<double, 3, 4>::Zero(), "x", 640, 480, "P"), gv::Error);
}

void expect_bad_text(gv::Rig (*reader)(const std::string&), const std::string& text, const std::string& reason) {
  const gv::test::ScratchFolder scratch("calibration-test");
  const fs::path path = write_file(scratch, "calib.txt", text);
  try {
    reader(path.string());
    ADD_FAILURE() << "no error for " << reason;
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.reason();
  }
}

TEST(Calibration, BadTexts) {
  const std::string line = "a.png 800 0 320 0 800 240 0 0 1 1 0 0 0 1 0 0 0 1 0 0 1\n";
  expect_bad_text(gv::read_middlebury_par, "", "empty file");
  expect_bad_text(gv::read_middlebury_par, "2\n" + line, "truncated: 2 cameras declared, 1 found");
  expect_bad_text(gv::read_middlebury_par, "1\na.png 800 0 320\n", "truncated");
  expect_bad_text(gv::read_middlebury_par, "1\n" + std::regex_replace(line, std::regex(" 800 0 320"), " nan 0 320"),
                  "camera a: K is not finite");
  expect_bad_text(gv::read_middlebury_par, "1\n" + std::regex_replace(line, std::regex(" 1 0 0 0 1 0"), " 2 0 0 0 1 0"),
                  "camera a: R is not a rotation");
  expect_bad_text(gv::read_middlebury_par, "1\n" + std::regex_replace(line, std::regex("800 0 320"), "800 x 320"),
                  "line 2: camera a K: 'x' is not a number");
  expect_bad_text(gv::read_middlebury_par, "1\n" + line + line, "more than the 1 cameras");
  expect_bad_text(gv::read_middlebury_par, "2\n" + line + line, "camera a: name used twice");
  expect_bad_text(gv::read_middlebury_par, "-4\n", "camera count -4 is not positive");
  const std::string block = "0\n900 -1 512\n0 900 384\n0 0 1\n-0.04 0.06\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
  expect_bad_text(gv::read_tsinghua_calib, block.substr(0, block.size() - 12), "truncated");
  expect_bad_text(gv::read_tsinghua_calib, std::regex_replace(block, std::regex("-0.04"), "inf"),
                  "camera cam00: dist is not finite");
  expect_bad_text(gv::read_tsinghua_calib, block + block, "camera cam00: name used twice");
}

} // namespace
