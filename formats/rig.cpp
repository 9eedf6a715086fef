#include "formats/rig.h"
#include "formats/png.h"
#include "formats/yaml.h"

#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"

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

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path, "cannot read");
  return text.str();
}

// Width and height from a PNG's IHDR chunk, without decoding the image.
bool png_size(const fs::path& path, int& width, int& height) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24];
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return false;
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(h, signature, 8) != 0 || std::memcmp(h + 12, "IHDR", 4) != 0) return false;
  auto be32 = [&](int at) {
    return int((unsigned(h[at]) << 24) | (unsigned(h[at + 1]) << 16) | (unsigned(h[at + 2]) << 8) |
               unsigned(h[at + 3]));
  };
  width = be32(16);
  height = be32(20);
  return width > 0 && height > 0;
}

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

// Real calibrations print rotations to six or seven digits (|RᵀR − I| of 1e-5 to 1e-4 is normal): a
// matrix that is a rotation to within 1e-2 is replaced by the nearest rotation (U·Vᵀ of its SVD), with a
// note; one that is off by more, or mirrors, is no rotation at all and check_camera refuses it. Matrices
// already within 1e-5 are kept as they are, so the rigs gv writes read back bit for bit.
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

// The image of a camera beside a calibration file, in the folder itself or in images/.
void size_from_images(Camera& c, const fs::path& dir, const std::vector<std::string>& names, int width,
                      int height) {
  for (const std::string& n : names)
    for (const fs::path& p : {dir / n, dir / "images" / n})
      if (png_size(p, c.width, c.height)) return;
  c.width = width;
  c.height = height;
}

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

// The lowest point, along up, of a coarse visual hull carved from the silhouettes (centre sampling of
// a grid around the ring's centre; a point outside an image is carved). NaN when a silhouette is
// missing or nothing is left.
double hull_floor(const Rig& rig, const std::vector<cv::Mat>& silhouettes) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Camera& c : rig.cameras) centre += c.centre() / double(rig.cameras.size());
  double radius = 0;
  for (const Camera& c : rig.cameras) radius += (c.centre() - centre).norm() / double(rig.cameras.size());
  const Eigen::Vector3d e1 = rig.up.unitOrthogonal(), e2 = rig.up.cross(e1);
  const int n = 48;
  const double step = radius / n;
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = -n; k < n; ++k)
    for (int i = -n / 2; i < n / 2; ++i)
      for (int j = -n / 2; j < n / 2; ++j) {
        const Eigen::Vector3d X = centre + step * ((i + 0.5) * e1 + (j + 0.5) * e2 + (k + 0.5) * rig.up);
        bool inside = true;
        for (size_t c = 0; c < rig.cameras.size() && inside; ++c) {
          const Camera& cam = rig.cameras[c];
          const Eigen::Vector2d p = cam.project(X);
          const int u = int(std::lround(p.x())), v = int(std::lround(p.y()));
          inside = cam.in_front(X) && u >= 0 && v >= 0 && u < silhouettes[c].cols && v < silhouettes[c].rows &&
                   silhouettes[c].at<uchar>(v, u) >= 128;
        }
        if (inside) lowest = std::min(lowest, rig.up.dot(X) - 0.5 * step);
      }
  return std::isfinite(lowest) ? lowest : std::numeric_limits<double>::quiet_NaN();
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

Rig read_middlebury_par(const std::string& path) {
  Tokens in(path);
  const int count = in.integer("camera count");
  if (count <= 0) throw Error(path, "camera count " + std::to_string(count) + " is not positive");
  const fs::path dir = fs::path(path).parent_path();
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
    size_from_images(c, dir, {image}, 640, 480);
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
  const fs::path dir = fs::path(path).parent_path();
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
    std::vector<std::string> images;
    const fs::path folder = dir / "images";
    std::error_code ec;
    if (fs::is_directory(folder, ec)) {
      // WD2_7_00020.png, or WD2_7.png and 7.png in sets of one frame; any case.
      const std::regex own("(.*_)?" + std::to_string(index) + "(_[^_]*)?\\.png", std::regex::icase);
      for (const auto& e : fs::directory_iterator(folder, ec))
        if (std::regex_match(e.path().filename().string(), own)) images.push_back(e.path().filename().string());
      std::sort(images.begin(), images.end());
    }
    size_from_images(c, dir, images, 1024, 768);
    orthonormalise_rotation(c, path);
    check_camera(c, path);
    rig.cameras.push_back(c);
  }
  // The dome's world is camera 0's frame, and camera 0 looks down at the floor: up is the normal of the
  // camera ring, and the floor the lowest point of the person's visual hull where the silhouettes are
  // beside the file. The unit is not stated: the hull is 16 units tall, decimetres for an adult.
  rig.units = "dm";
  rig.up = ring_up(rig);
  std::vector<cv::Mat> silhouettes;
  for (const Camera& c : rig.cameras) {
    const std::regex own(".*_" + std::to_string(std::stoi(c.name.substr(3))) + "_[0-9]+_segmented\\.png");
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir / "silhouettes", ec))
      if (std::regex_match(e.path().filename().string(), own)) names.push_back(e.path().string());
    std::sort(names.begin(), names.end());
    if (names.empty()) break;
    cv::Mat m;
    try {
      m = read_png(names[0], PngChannels::grey);
    } catch (const Error&) {
      break;
    }
    silhouettes.push_back(m);
  }
  std::ostringstream note;
  note << "Tsinghua dome calibration: the world is camera 0's frame. Units, up and floor are inferred, not\n"
          "stated: dm because the person is 16 units tall; up is the normal of the camera ring ("
       << std::acos(std::clamp(-rig.up.y(), -1.0, 1.0)) * 180 / M_PI << " degrees from camera 0's -y)";
  const double floor = silhouettes.size() == rig.cameras.size() ? hull_floor(rig, silhouettes) : NAN;
  if (std::isfinite(floor)) {
    rig.floor = floor;
    note << ";\nthe floor is the lowest point of a coarse visual hull of the first frame's silhouettes";
  } else {
    rig.floor = rig.up.dot(-8.9 * Eigen::Vector3d::UnitY() + 23.75 * Eigen::Vector3d::UnitZ());
    note << ";\nthe floor is at the feet of the data set's README (y = 8.9 at z = 23.75; no silhouettes here)";
  }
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
    Camera c;
    const fs::path silhouette =
        fs::path(dir) / ".." / "silhouettes" / ("Silhouette" + std::to_string(i) + "_0000.png");
    if (!png_size(silhouette, c.width, c.height)) {
      c.width = 1600;
      c.height = 1200;
    }
    rig.cameras.push_back(camera_from_projection(read_projection_matrix(file.string()),
                                                 "cam" + std::to_string(i), c.width, c.height, file.string()));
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
