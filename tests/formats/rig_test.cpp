#include "formats/rig.h"

#include "libshared/error.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(GV_SOURCE_DIR) / ".." / "shared" / "data";

class Temp {
public:
  Temp() {
    dir_ = fs::temp_directory_path() / ("gv-rig-test-" + std::to_string(::getpid()) + "-" + std::to_string(next_++));
    fs::create_directories(dir_);
  }
  ~Temp() { fs::remove_all(dir_); }
  fs::path file(const std::string& name, const std::string& text = "") const {
    if (!text.empty()) std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }

private:
  fs::path dir_;
  static inline int next_ = 0;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

gv::Rig sample_rig() {
  gv::Rig rig;
  for (int i = 0; i < 3; ++i) {
    gv::Camera c;
    c.name = "cam" + std::to_string(i);
    c.width = 640 + i;
    c.height = 480;
    c.K << 812.123456789012345 + i, -0.7, 320.1, 0, 809.98765, 241.3, 0, 0, 1;
    c.dist << -0.1 / 3, 0.02, 1e-4, -2e-4, 1.0 / 7;
    c.R = Eigen::AngleAxisd(0.1 + i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    c.t = Eigen::Vector3d(0.1, std::sqrt(2.0), -3.0 / 11);
    rig.cameras.push_back(c);
  }
  rig.up = Eigen::Vector3d(0, -1, 0);
  rig.floor = -8.9;
  rig.units = "dm";
  rig.comment = "first note\nsecond note";
  return rig;
}

TEST(Rig, RoundTripIsExactAndByteStable) {
  Temp tmp;
  const gv::Rig rig = sample_rig();
  gv::write_rig(rig, tmp.file("a.yaml").string());
  const gv::Rig back = gv::read_rig(tmp.file("a.yaml").string());
  ASSERT_EQ(back.cameras.size(), rig.cameras.size());
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const gv::Camera &a = rig.cameras[i], &b = back.cameras[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.K, b.K);
    EXPECT_EQ(a.dist, b.dist);
    EXPECT_EQ(a.R, b.R);
    EXPECT_EQ(a.t, b.t);
  }
  EXPECT_EQ(back.up, rig.up);
  EXPECT_EQ(back.floor, rig.floor);
  EXPECT_EQ(back.units, rig.units);
  gv::Rig again = back;
  again.comment = rig.comment; // comments are for people: the reader does not keep them
  gv::write_rig(again, tmp.file("b.yaml").string());
  const std::string text = slurp(tmp.file("a.yaml"));
  EXPECT_EQ(text, slurp(tmp.file("b.yaml")));
  EXPECT_NE(text.find("# first note\n# second note\n"), std::string::npos);
  EXPECT_FALSE(std::regex_search(text, std::regex("[0-9]{4}-[0-9]{2}-[0-9]{2}|[0-9]{2}:[0-9]{2}:[0-9]{2}")));
  EXPECT_FALSE(fs::exists(tmp.file("a.yaml").string() + ".tmp"));
}

TEST(Rig, OpenCVReadsIt) {
  Temp tmp;
  const gv::Rig rig = sample_rig();
  gv::write_rig(rig, tmp.file("a.yaml").string());
  cv::FileStorage fs(tmp.file("a.yaml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat K;
  fs["cameras"][1]["K"] >> K;
  ASSERT_EQ(K.rows, 3);
  EXPECT_EQ(K.at<double>(0, 0), rig.cameras[1].K(0, 0));
  EXPECT_EQ(K.at<double>(0, 1), rig.cameras[1].K(0, 1));
  EXPECT_EQ(std::string(fs["cameras"][2]["name"]), "cam2");
}

// The YAML of sample_rig with one substitution, for the bad-value cases.
std::string edited(const std::string& from, const std::string& to) {
  Temp tmp;
  gv::write_rig(sample_rig(), tmp.file("a.yaml").string());
  std::string text = slurp(tmp.file("a.yaml"));
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Reading text must fail with one gv::Error naming the file and containing `reason`, and OpenCV must
// print nothing.
void expect_bad(const std::string& text, const std::string& reason) {
  Temp tmp;
  const fs::path path = tmp.file("bad.yaml", text.empty() ? " " : text);
  if (text.empty()) std::ofstream(path, std::ios::trunc);
  testing::internal::CaptureStderr();
  try {
    gv::read_rig(path.string());
    ADD_FAILURE() << "no error for " << reason;
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.reason();
    EXPECT_EQ(e.reason().find('\n'), std::string::npos) << e.reason();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Rig, UnknownKeysAreIgnored) {
  Temp tmp;
  const fs::path path = tmp.file("extra.yaml", edited("width: 641", "width: 641\n      lens: zoom\n      skip: [ 0 ]"));
  EXPECT_EQ(gv::read_rig(path.string()).cameras[1].width, 641);
}

TEST(Rig, BadValues) {
  const gv::Rig rig = sample_rig();
  expect_bad(edited("name: cam1", "name: cam0"), "camera cam0: name used twice");
  expect_bad(edited("name: cam1", "name: \"\""), "empty name");
  expect_bad(edited("name: cam1", "name: mask"), "camera mask: name must be a plain folder name");
  expect_bad(edited("width: 641", "width: 0"), "camera cam1: image size 0×480");
  expect_bad(edited("height: 480", "height: -3"), "camera cam0: image size 640×-3");
  expect_bad(edited("width: 641", "width: 6.5"), "camera cam1: width is not an integer");
  expect_bad(edited("data: [ 8.1312345678901238e+02", "data: [ .nan"), "camera cam1: K is not finite");
  expect_bad(edited("data: [ 8.1312345678901238e+02", "data: [ -8.1312345678901238e+02"),
             "camera cam1: K's focal lengths are not positive");
  // cam0's R with its first entry scaled by 1.01, and its reflection −R.
  const Eigen::Matrix3d& R = rig.cameras[0].R;
  const std::string yaml = edited("name: cam2", "name: cam2");
  const size_t data_at = yaml.find("data: [ ", yaml.find("R: !!opencv-matrix")) + 8;
  const size_t first_end = yaml.find(',', data_at), close = yaml.find(']', data_at);
  expect_bad(yaml.substr(0, data_at) + std::to_string(R(0, 0) * 1.01) + yaml.substr(first_end),
             "camera cam0: R is not a rotation");
  std::ostringstream negated;
  negated.precision(17);
  for (int i = 0; i < 9; ++i) negated << -R(i / 3, i % 3) << (i < 8 ? ", " : " ");
  expect_bad(yaml.substr(0, data_at) + negated.str() + yaml.substr(close), "camera cam0: R is not a rotation");
  expect_bad(edited("rows: 3\n         cols: 3\n         dt: d\n         data: [ 8.12",
                    "rows: 1\n         cols: 9\n         dt: d\n         data: [ 8.12"),
             "camera cam0: K is 1×9, not 3×3");
  // OpenCV would allocate and clear rows × cols elements before reading the data: refused first.
  expect_bad(edited("rows: 3\n         cols: 3\n         dt: d\n         data: [ 8.12",
                    "rows: 3\n         cols: 100000000\n         dt: d\n         data: [ 8.12"),
             "camera cam0: K has no small positive rows and cols");
  expect_bad(edited("      t: !!opencv-matrix", "      u: !!opencv-matrix"), "camera cam0: no t");
  expect_bad(edited("      K: !!opencv-matrix", "      K: 3\n      k: !!opencv-matrix"),
             "camera cam0: K is not an !!opencv-matrix");
  expect_bad(edited("cameras:", "lenses:"), "no cameras");
  expect_bad(edited("up: [ 0., -1., 0. ]", "up: [ 0., -2., 0. ]"), "up is not a unit vector");
  expect_bad(edited("floor: -8.9000000000000004e+00", "floor: low"), "floor is not a number");
}

// A rotation printed to four decimals, as real calibration files print them, is off by ~1e-4: it is
// read as the nearest rotation, not refused; and the Middlebury reader does the same.
TEST(Rig, RotationsPrintedToFewDigitsAreMadeOrthonormal) {
  const gv::Rig rig = sample_rig();
  const Eigen::Matrix3d& R = rig.cameras[0].R;
  const std::string yaml = edited("name: cam2", "name: cam2");
  const size_t data_at = yaml.find("data: [ ", yaml.find("R: !!opencv-matrix")) + 8;
  const size_t close = yaml.find(']', data_at);
  std::ostringstream rounded;
  rounded << std::fixed;
  rounded.precision(4);
  for (int i = 0; i < 9; ++i) rounded << R(i / 3, i % 3) << (i < 8 ? ", " : " ");
  Temp temp;
  const fs::path file = temp.file("cameras.yaml", yaml.substr(0, data_at) + rounded.str() + yaml.substr(close));
  const gv::Rig read = gv::read_rig(file.string());
  const Eigen::Matrix3d& Q = read.cameras[0].R;
  EXPECT_LT((Q.transpose() * Q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(Q.determinant(), 1, 1e-12);
  EXPECT_LT((Q - R).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_EQ(read.cameras[1].R, rig.cameras[1].R) << "a rotation to 1e-5 is kept bit for bit";

  const std::string par = "1\na.png 800 0 320 0 800 240 0 0 1 0.7071 -0.7071 0 0.7071 0.7071 0 0 0 1 0 0 1\n";
  const gv::Rig middlebury = gv::read_middlebury_par(temp.file("a_par.txt", par).string());
  const Eigen::Matrix3d& M = middlebury.cameras[0].R;
  EXPECT_LT((M.transpose() * M - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Rig, BadFiles) {
  Temp tmp;
  expect_bad("", "empty file");
  expect_bad("%YAML:1.0\n---\ncameras:\n   - { name: a, width: 3", "not an OpenCV YAML file");
  expect_bad("%YAML:1.0\n---\ncameras: [ 1, 2 ]\n", "camera #0 is not a map");
  expect_bad("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", "not an OpenCV YAML file");
  // OpenCV 4.6's YAML parser looped forever on this one (tests/fuzz/regressions/rig).
  expect_bad("%YAML:1.0\n t:0\n- \n-", "not an OpenCV YAML file: line 2:");
  // libyaml's time grows with the square of the nesting: refused as it opens.
  expect_bad("%YAML:1.0\n---\ncameras: " + std::string(100000, '['), "nested more than 64 deep");
  expect_bad("%YAML:1.0\n---\na: &x [ 1 ]\ncameras: *x\n", "aliases (*name) are not read");
  expect_bad("just words\n", "");
  std::string whole = edited("name: cam1", "name: cam1");
  expect_bad(whole.substr(0, whole.size() * 2 / 3), "");
  try {
    gv::read_rig((tmp.file("missing.yaml")).string());
    ADD_FAILURE();
  } catch (const gv::Error& e) {
    EXPECT_NE(e.reason().find("cannot open"), std::string::npos);
  }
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

TEST(RigData, MiddleburyDino) {
  check_middlebury("middlebury_dinoSparseRing", "dinoSR_par.txt", {-0.061897, -0.018874, -0.057845},
                   {0.010897, 0.068227, 0.015495});
}

TEST(RigData, MiddleburyTemple) {
  check_middlebury("middlebury_templeSparseRing", "templeSR_par.txt", {-0.073568, 0.021728, -0.012445},
                   {0.028855, 0.181892, 0.062736});
}

TEST(RigData, Tsinghua) {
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
  // The person's feet are on the floor: below camera 0 by some 10 to 25 dm.
  EXPECT_LT(rig.floor, -10);
  EXPECT_GT(rig.floor, -25);
  EXPECT_NE(rig.comment.find("visual hull"), std::string::npos);
}

TEST(RigData, MitProjectionMatrices) {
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

TEST(Rig, ProjectionDecompositionOfANegativeMatrix) {
  const gv::Camera truth = sample_rig().cameras[1];
  const Eigen::Matrix<double, 3, 4> P = -2.5 * truth.projection();
  const gv::Camera c = gv::camera_from_projection(P, "x", 640, 480, "P");
  EXPECT_LT((c.K - truth.K).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((c.R - truth.R).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((c.t - truth.t).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(gv::camera_from_projection(Eigen::Matrix<double, 3, 4>::Zero(), "x", 640, 480, "P"), gv::Error);
}

void expect_bad_text(gv::Rig (*reader)(const std::string&), const std::string& text, const std::string& reason) {
  Temp tmp;
  const fs::path path = tmp.file("calib.txt", text);
  if (text.empty()) std::ofstream(path, std::ios::trunc);
  try {
    reader(path.string());
    ADD_FAILURE() << "no error for " << reason;
  } catch (const gv::Error& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.reason();
  }
}

TEST(Rig, BadCalibrationTexts) {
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
