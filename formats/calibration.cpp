#include "formats/calibration.h"

#include "libshared/error.h"
#include "libshared/read_text.h"

#include <Eigen/Dense>

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace gv {
namespace {

// Whitespace-separated numbers of a calibration text file, with the line each came from for messages.
struct Tokens {
  std::string path;
  std::vector<std::string> words;
  std::vector<int> lines;
  size_t next = 0;

  explicit Tokens(const std::string& file) : path(file) {
    std::istringstream text(read_text(file));
    std::string line, word;
    for (int n = 1; std::getline(text, line); ++n) {
      std::istringstream in(line);
      while (in >> word) {
        words.push_back(word);
        lines.push_back(n);
      }
    }
    if (words.empty()) throw Error(path, "empty file");
  }
  bool done() const { return next >= words.size(); }
  std::string word(const std::string& what) {
    if (done()) throw Error(path, "truncated: " + what + " missing at the end of the file");
    return words[next++];
  }
  double number(const std::string& what) {
    const std::string w = word(what);
    const int line = lines[next - 1];
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0' || errno == ERANGE)
      throw Error(path, "line " + std::to_string(line) + ": " + what + ": '" + w + "' is not a number");
    return v;
  }
  int integer(const std::string& what) {
    const int line = next < lines.size() ? lines[next] : 0;
    const double v = number(what);
    if (v != std::floor(v) || std::abs(v) > 1e6)
      throw Error(path, "line " + std::to_string(line) + ": " + what + " is not a count or index");
    return int(v);
  }
  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix(const std::string& what) {
    Eigen::Matrix<double, Rows, Cols> m;
    for (int r = 0; r < Rows; ++r)
      for (int c = 0; c < Cols; ++c) m(r, c) = number(what);
    return m;
  }
};

// The normal of the least-squares plane through the camera centres, pointing against the cameras'
// mean image-down axis: the up direction of a studio whose cameras hang on a level ring.
Eigen::Vector3d ring_up(const Rig& rig) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), down = Eigen::Vector3d::Zero();
  for (const Camera& c : rig.cameras) mean += c.centre() / double(rig.cameras.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Camera& c : rig.cameras) {
    scatter += (c.centre() - mean) * (c.centre() - mean).transpose();
    down += c.R.row(1).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  Eigen::Vector3d up = eigen.eigenvectors().col(0);
  return up.dot(down) > 0 ? Eigen::Vector3d(-up) : up;
}

} // namespace

Rig read_middlebury_par(const std::string& path) {
  Tokens in(path);
  const int count = in.integer("camera count");
  if (count <= 0) throw Error(path, "camera count " + std::to_string(count) + " is not positive");
  Rig rig;
  for (int i = 0; i < count; ++i) {
    if (in.done())
      throw Error(path, "truncated: " + std::to_string(count) + " cameras declared, " + std::to_string(i) +
                            " found");
    const std::string image = in.word("image name");
    Camera c;
    c.name = fs::path(image).stem().string();
    c.K = in.matrix<3, 3>("camera " + c.name + " K");
    c.R = in.matrix<3, 3>("camera " + c.name + " R");
    c.t = in.matrix<3, 1>("camera " + c.name + " t");
    c.width = 640;
    c.height = 480;
    orthonormalise_rotation(c, path);
    check_camera(c, path);
    rig.cameras.push_back(c);
  }
  if (!in.done()) throw Error(path, "more than the " + std::to_string(count) + " cameras declared");
  rig.units = "m";
  rig.up = Eigen::Vector3d::UnitZ();
  rig.comment = "Middlebury multi-view stereo calibration: metres; it states no up direction or floor (these are placeholders)";
  check_rig(rig, path);
  return rig;
}

Rig read_tsinghua_calib(const std::string& path) {
  Tokens in(path);
  Rig rig;
  while (!in.done()) {
    const int index = in.integer("camera index");
    char name[16];
    std::snprintf(name, sizeof name, "cam%02d", index);
    Camera c;
    c.name = name;
    const std::string who = "camera " + c.name;
    c.K = in.matrix<3, 3>(who + " K");
    c.dist[0] = in.number(who + " k1");
    c.dist[1] = in.number(who + " k2");
    const auto Rt = in.matrix<3, 4>(who + " [R|t]");
    c.R = Rt.leftCols<3>();
    c.t = Rt.col(3);
    c.width = 1024;
    c.height = 768;
    orthonormalise_rotation(c, path);
    check_camera(c, path);
    rig.cameras.push_back(c);
  }
  // The dome's world is camera 0's frame, and camera 0 looks down at the floor: up is the normal of the
  // camera ring. The unit is not stated: the person's visual hull is 16 units tall, decimetres for an
  // adult.
  rig.units = "dm";
  rig.up = ring_up(rig);
  // The README's hull spans y = -7.1 .. 8.9 around z = 23.75, and camera 0's y points down the body.
  rig.floor = rig.up.dot(8.9 * Eigen::Vector3d::UnitY() + 23.75 * Eigen::Vector3d::UnitZ());
  std::ostringstream note;
  note << "Tsinghua dome calibration: the world is camera 0's frame. Units, up and floor are inferred, not\n"
          "stated: dm because the person is 16 units tall; up is the normal of the camera ring ("
       << std::acos(std::clamp(-rig.up.y(), -1.0, 1.0)) * 180 / M_PI << " degrees from camera 0's -y)";
  note << ";\nthe floor is at the feet of the data set's README (y = 8.9 at z = 23.75)";
  rig.comment = note.str();
  check_rig(rig, path);
  return rig;
}

Eigen::Matrix<double, 3, 4> read_projection_matrix(const std::string& path) {
  Tokens in(path);
  const auto P = in.matrix<3, 4>("projection matrix");
  if (!in.done()) throw Error(path, "more than the 12 numbers of a 3×4 projection matrix");
  if (!P.allFinite()) throw Error(path, "projection matrix is not finite");
  return P;
}

Camera camera_from_projection(const Eigen::Matrix<double, 3, 4>& P, const std::string& name, int width,
                              int height, const std::string& file) {
  const Eigen::Matrix3d M = P.leftCols<3>();
  if (!M.allFinite() || std::abs(M.determinant()) < 1e-12 * std::pow(M.norm(), 3))
    throw Error(file, "camera " + name + ": projection matrix is singular");
  // RQ decomposition M = K·R through the QR decomposition of the row-reversed matrix.
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J(0, 2) = J(1, 1) = J(2, 0) = 1;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr((J * M).transpose());
  const Eigen::Matrix3d Q = qr.householderQ();
  const Eigen::Matrix3d U = qr.matrixQR().triangularView<Eigen::Upper>();
  Eigen::Matrix3d K = J * U.transpose() * J;
  Eigen::Matrix3d R = J * Q.transpose();
  const Eigen::Vector3d sign = K.diagonal().array().sign();
  K = K * sign.asDiagonal();
  R = sign.asDiagonal() * R;
  // P and −P are the same camera; the one with det R = +1 is the rotation.
  double scale = 1;
  if (R.determinant() < 0) {
    R = -R;
    scale = -1;
  }
  Camera c;
  c.name = name;
  c.width = width;
  c.height = height;
  c.t = K.triangularView<Eigen::Upper>().solve(scale * P.col(3));
  c.K = K / K(2, 2);
  c.K(1, 0) = c.K(2, 0) = c.K(2, 1) = 0;
  c.K(2, 2) = 1;
  c.R = R;
  check_camera(c, file);
  return c;
}

Rig read_mit_calibration(const std::string& dir) {
  Rig rig;
  for (int i = 1;; ++i) {
    const fs::path file = fs::path(dir) / ("Camera" + std::to_string(i) + ".Pmat.cal");
    std::error_code ec;
    if (!fs::exists(file, ec)) break;
    rig.cameras.push_back(camera_from_projection(read_projection_matrix(file.string()), "cam" + std::to_string(i),
                                                 1600, 1200, file.string()));
  }
  if (rig.cameras.empty()) throw Error(dir, "no Camera1.Pmat.cal");
  rig.units = "m";
  rig.up = Eigen::Vector3d::UnitY();
  rig.floor = 0;
  rig.comment = "MIT articulated mesh animation calibration: metres, y up, floor y = 0";
  check_rig(rig, dir);
  return rig;
}

} // namespace gv
