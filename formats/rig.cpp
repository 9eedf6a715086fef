#include "formats/rig.h"
#include "formats/yaml.h"

#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/read_text.h"

#include <Eigen/Dense>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/core/utils/logger.hpp>

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace gv {

namespace {

constexpr int max_image_side = 1 << 16;

std::string describe(const cv::Exception& e) {
  std::string reason = e.err.empty() ? e.msg : e.err;
  for (char& c : reason)
    if (c == '\n' || c == '\r') c = ' ';
  return reason;
}

// OpenCV logs warnings of its own on stderr; a gv tool says what is wrong in one line.
void silence_opencv() {
  static const bool silenced = [] {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)silenced;
}

// An !!opencv-matrix: rows, cols, dt (one channel) and rows × cols numbers in data.
template <int Rows, int Cols>
Eigen::Matrix<double, Rows, Cols> read_matrix(const YamlNode& node, const std::string& key,
                                              const std::string& file, const std::string& camera) {
  const std::string who = "camera " + camera + ": " + key;
  const YamlNode n = node[key];
  if (n.empty()) throw Error(file, "camera " + camera + ": no " + key);
  if (!n.is_map() || n["data"].empty()) throw Error(file, who + " is not an !!opencv-matrix");
  const std::optional<long long> rows = n["rows"].integer(), cols = n["cols"].integer();
  if (!rows || !cols || *rows < 1 || *cols < 1 || *rows > 16 || *cols > 16)
    throw Error(file, who + " has no small positive rows and cols");
  static const std::regex one_channel("1?[ucwsifdh]");
  if (!std::regex_match(n["dt"].text(), one_channel)) throw Error(file, who + " has several channels or no dt");
  // dist may be written as a row (OpenCV's habit) or a column.
  const bool vector = Rows == 1 || Cols == 1;
  if (!(*rows == Rows && *cols == Cols) && !(vector && *rows == Cols && *cols == Rows))
    throw Error(file, who + " is " + std::to_string(*rows) + "×" + std::to_string(*cols) + ", not " +
                          std::to_string(Rows) + "×" + std::to_string(Cols));
  const YamlNode data = n["data"];
  if (!data.is_sequence() || data.size() != size_t(Rows * Cols))
    throw Error(file, who + "'s data is not a sequence of " + std::to_string(Rows * Cols) + " numbers");
  Eigen::Matrix<double, Rows, Cols> e;
  for (int i = 0; i < Rows * Cols; ++i) {
    const std::optional<double> v = data[size_t(i)].number();
    if (!v) throw Error(file, who + "'s data is not a sequence of " + std::to_string(Rows * Cols) + " numbers");
    e(i / Cols, i % Cols) = *v;  // row-major, as OpenCV writes; a vector's order is the same either way
  }
  return e;
}

int read_size(const YamlNode& node, const std::string& key, const std::string& file, const std::string& camera) {
  const YamlNode n = node[key];
  if (n.empty()) throw Error(file, "camera " + camera + ": no " + key);
  const std::optional<long long> v = n.integer();
  if (!v) throw Error(file, "camera " + camera + ": " + key + " is not an integer");
  // Beyond int, the size check refuses it as out of range.
  return int(std::clamp<long long>(*v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

Camera read_camera(const YamlNode& node, int i, const std::string& file) {
  Camera c;
  const std::string label = "#" + std::to_string(i);
  if (!node.is_map()) throw Error(file, "camera " + label + " is not a map");
  const YamlNode name = node["name"];
  if (name.empty()) throw Error(file, "camera " + label + ": no name");
  if (!name.is_scalar()) throw Error(file, "camera " + label + ": name is not a string");
  c.name = name.text();
  const std::string who = c.name.empty() ? label : c.name;
  c.width = read_size(node, "width", file, who);
  c.height = read_size(node, "height", file, who);
  c.K = read_matrix<3, 3>(node, "K", file, who);
  c.dist = read_matrix<5, 1>(node, "dist", file, who);
  c.R = read_matrix<3, 3>(node, "R", file, who);
  c.t = read_matrix<3, 1>(node, "t", file, who);
  orthonormalise_rotation(c, file);
  check_camera(c, file);
  return c;
}

} // namespace

int Rig::index(const std::string& name, const std::string& file) const {
  for (size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i].name == name) return int(i);
  throw Error(file, "no camera named " + name);
}

void check_camera(const Camera& c, const std::string& file) {
  const std::string who = "camera " + (c.name.empty() ? std::string("(unnamed)") : c.name) + ": ";
  if (c.name.empty()) throw Error(file, who + "empty name");
  // The name is a folder of the capture tree, beside mask/.
  static const std::regex folder_name("[A-Za-z0-9_][A-Za-z0-9_.-]*");
  if (!std::regex_match(c.name, folder_name) || c.name == "mask")
    throw Error(file, who + "name must be a plain folder name (letters, digits, _ . -), not 'mask'");
  if (c.width <= 0 || c.height <= 0 || c.width > max_image_side || c.height > max_image_side)
    throw Error(file, who + "image size " + std::to_string(c.width) + "×" + std::to_string(c.height) +
                          " is not between 1 and " + std::to_string(max_image_side));
  if (!c.K.allFinite()) throw Error(file, who + "K is not finite");
  if (!(c.K(0, 0) > 0) || !(c.K(1, 1) > 0)) throw Error(file, who + "K's focal lengths are not positive");
  if (c.K(1, 0) != 0 || c.K(2, 0) != 0 || c.K(2, 1) != 0 || c.K(2, 2) != 1)
    throw Error(file, who + "K is not upper triangular with K(2,2) = 1");
  if (!c.dist.allFinite()) throw Error(file, who + "dist is not finite");
  if (!c.R.allFinite()) throw Error(file, who + "R is not finite");
  // Calibrations printed with 6 decimals (the Tsinghua dome's) or from single precision (Middlebury's)
  // are rotations only to about 2e-6; readers make those off by more orthonormal first.
  const double off = (c.R.transpose() * c.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-5 || c.R.determinant() < 0) {
    std::ostringstream why;
    why << who << "R is not a rotation (max |RᵀR − I| = " << off << ", det = " << c.R.determinant() << ")";
    throw Error(file, why.str());
  }
  if (!c.t.allFinite()) throw Error(file, who + "t is not finite");
}

void orthonormalise_rotation(Camera& c, const std::string& file) {
  if (!c.R.allFinite()) return;
  const double off = (c.R.transpose() * c.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off <= 1e-5 || off > 1e-2 || c.R.determinant() <= 0) return;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(c.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  c.R = svd.matrixU() * svd.matrixV().transpose();
  std::ostringstream what;
  what << file << ": camera " << c.name << ": R made orthonormal (max |RᵀR − I| was " << off << ")";
  note(what.str());
}

void check_rig(const Rig& rig, const std::string& file) {
  if (rig.cameras.empty()) throw Error(file, "no cameras");
  std::set<std::string> names;
  for (const Camera& c : rig.cameras) {
    check_camera(c, file);
    if (!names.insert(c.name).second) throw Error(file, "camera " + c.name + ": name used twice");
  }
  if (!rig.up.allFinite() || std::abs(rig.up.norm() - 1) > 1e-6) throw Error(file, "up is not a unit vector");
  if (!std::isfinite(rig.floor)) throw Error(file, "floor is not finite");
  if (rig.units.empty()) throw Error(file, "units is empty");
}

Rig read_rig(const std::string& path) {
  const std::string text = read_text(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path, "empty file");
  const YamlDocument yaml(text, path);
  const YamlNode root = yaml.root();
  if (!root.is_map()) throw Error(path, "not a map of cameras, up, floor and units");
  const YamlNode cameras = root["cameras"];
  if (cameras.empty()) throw Error(path, "no cameras");
  if (!cameras.is_sequence()) throw Error(path, "cameras is not a sequence");
  Rig rig;
  for (size_t i = 0; i < cameras.size(); ++i) rig.cameras.push_back(read_camera(cameras[i], int(i), path));
  if (const YamlNode up = root["up"]; !up.empty()) {
    if (up.size() != 3) throw Error(path, "up is not a sequence of 3 numbers");
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> v = up[size_t(k)].number();
      if (!v) throw Error(path, "up is not a sequence of 3 numbers");
      rig.up[k] = *v;
    }
  }
  if (const YamlNode floor = root["floor"]; !floor.empty()) {
    const std::optional<double> v = floor.number();
    if (!v) throw Error(path, "floor is not a number");
    rig.floor = *v;
  }
  if (const YamlNode units = root["units"]; !units.empty()) {
    if (!units.is_scalar() || units.number()) throw Error(path, "units is not a string");
    rig.units = units.text();
  }
  check_rig(rig, path);
  return rig;
}

void write_rig(const Rig& rig, const std::string& path) {
  silence_opencv();
  check_rig(rig, path);
  std::string text;
  try {
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fs.writeComment(provenance());
    std::istringstream comment(rig.comment);
    for (std::string line; std::getline(comment, line);) fs.writeComment(line);
    fs << "units" << rig.units;
    fs << "up" << "[:" << rig.up.x() << rig.up.y() << rig.up.z() << "]";
    fs << "floor" << rig.floor;
    fs << "cameras" << "[";
    for (const Camera& c : rig.cameras) {
      cv::Mat K, dist, R, t;
      cv::eigen2cv(c.K, K);
      cv::eigen2cv(Eigen::Matrix<double, 1, 5>(c.dist.transpose()), dist);
      cv::eigen2cv(c.R, R);
      cv::eigen2cv(c.t, t);
      fs << "{" << "name" << c.name << "width" << c.width << "height" << c.height << "K" << K << "dist"
         << dist << "R" << R << "t" << t << "}";
    }
    fs << "]";
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    throw Error(path, "cannot write: " + describe(e));
  }
  AtomicOutput out(path);
  {
    std::ofstream file(out.temp_path(), std::ios::binary);
    file << text;
    if (!file.flush()) throw Error(path, std::string("cannot write: ") + std::strerror(errno));
  }
  out.commit();
}

} // namespace gv
