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
// read as the nearest rotation, not refused.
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

} // namespace
