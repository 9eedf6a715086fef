#include "tools/gv-import/import.h"

#include "formats/calibration.h"
#include "formats/capture.h"
#include "formats/png.h"
#include "formats/rig.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/visual_hull.h"

#include <opencv2/imgproc.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <regex>

namespace fs = std::filesystem;

namespace gv {
namespace {

// A way a data set names one camera's frames: a folder and a file-name pattern, matched without regard
// to case (CalibParams beside calibParams, .PNG beside .png); its first group, when the pattern has one
// and it matched, is the frame number. `shown` is the pattern as a person reads it, for messages.
struct Naming {
  std::string folder, pattern, shown;
};

// The files of a folder that one naming matches, in the order of their frame numbers (a name without one
// is frame 0, for sets of a single frame).
std::vector<fs::path> numbered(const fs::path& folder, const Naming& naming) {
  const std::regex pattern(naming.pattern, std::regex::icase);
  std::map<long, fs::path> found;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return {};
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, pattern)) found[m.size() > 1 && m[1].matched ? std::stol(m[1]) : 0] = entry.path();
  }
  std::vector<fs::path> files;
  for (auto& [frame, path] : found) files.push_back(path);
  return files;
}

// One camera's frames, in order: images and masks (either may be absent from a data set), and the names
// looked for, for the message when there are none.
struct Frames {
  std::vector<fs::path> images, masks;
  std::vector<std::string> looked_for;
};

// The files of the first naming that finds any: the numbered frames of a sequence, else the one image of a
// set that names images by camera alone.
std::vector<fs::path> first_found(const fs::path& dir, const std::vector<Naming>& namings, Frames& frames) {
  for (const Naming& n : namings) {
    frames.looked_for.push_back(n.folder == "." ? n.shown : n.folder + "/" + n.shown);
    if (auto files = numbered(dir / n.folder, n); !files.empty()) return files;
  }
  return {};
}

// The number in a converted camera's name: 7 for "cam07".
int camera_number(const Camera& c) { return std::stoi(c.name.substr(3)); }

std::vector<Frames> find_frames(const Dataset& set, const fs::path& dir, const Rig& rig) {
  std::vector<Frames> frames(rig.cameras.size());
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const Camera& c = rig.cameras[i];
    Frames& f = frames[i];
    switch (set.layout) {
    case DatasetLayout::middlebury:
      f.images = first_found(dir, {{"images", c.name + "\\.png", c.name + ".png"}, {".", c.name + "\\.png", c.name + ".png"}}, f);
      break;
    case DatasetLayout::tsinghua: {
      // WD2_7_00020.png, else WD2_7.png or 7.png; the prefix of a frame-less name holds no '_', so that
      // camera 1's frame 20 (WD2_1_20.png) is never taken for camera 20.
      const std::string n = std::to_string(camera_number(c));
      f.images = first_found(dir, {{"images", ".*_" + n + "_([0-9]+)\\.png", "*_" + n + "_<frame>.png"},
                                   {"images", "(?:[A-Za-z][^_]*_)?" + n + "\\.png", "*_" + n + ".png"}}, f);
      f.masks = first_found(dir, {{"silhouettes", ".*_" + n + "_([0-9]+)_segmented\\.png", "*_" + n + "_<frame>_segmented.png"},
                                  {"silhouettes", "(?:[A-Za-z][^_]*_)?" + n + "_segmented\\.png", "*_" + n + "_segmented.png"}}, f);
      break;
    }
    case DatasetLayout::mit: {
      const std::string n = std::to_string(camera_number(c));
      f.masks = first_found(dir, {{"silhouettes", "Silhouette" + n + "_([0-9]+)\\.png", "Silhouette" + n + "_<frame>.png"},
                                  {"silhouettes", "Silhouette" + n + "\\.png", "Silhouette" + n + ".png"}}, f);
      break;
    }
    }
  }
  return frames;
}

// Every camera has the same number of frames, and at least one.
int check_frames(const std::vector<Frames>& frames, const Rig& rig, const fs::path& dir) {
  const auto count = [&](const Frames& f) { return std::max(f.images.size(), f.masks.size()); };
  const size_t n = count(frames[0]);
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string who = "camera " + rig.cameras[i].name;
    if (count(frames[i]) == 0) {
      std::string looked;
      for (const std::string& l : frames[i].looked_for) looked += (looked.empty() ? "" : ", ") + l;
      throw Error(dir.string(), who + ": no image or silhouette (looked for " + looked + ")");
    }
    if (count(frames[i]) != n || (!frames[i].images.empty() && frames[i].images.size() != n) ||
        (!frames[i].masks.empty() && frames[i].masks.size() != n))
      throw Error(dir.string(), who + ": " + std::to_string(frames[i].images.size()) + " images and " +
                                    std::to_string(frames[i].masks.size()) + " silhouettes, camera " +
                                    rig.cameras[0].name + " has " + std::to_string(n) + " frames");
  }
  return int(n);
}

void link(const fs::path& target, const fs::path& link_path) {
  std::error_code ec;
  fs::create_symlink(target, link_path, ec);
  if (ec) throw Error(link_path.string(), "cannot make a link: " + ec.message());
}

// The Tsinghua silhouettes are RGB with R = G = B; the tree's masks are 8-bit grey.
cv::Mat read_grey_mask(const fs::path& from, const Camera& camera) {
  cv::Mat image = read_png(from, PngChannels::grey);
  if (image.cols != camera.width || image.rows != camera.height)
    throw Error(from.string(), "silhouette is " + std::to_string(image.cols) + "×" + std::to_string(image.rows) +
                                   ", camera " + camera.name + " is " + std::to_string(camera.width) + "×" +
                                   std::to_string(camera.height));
  return image;
}

void write_grey_mask(const fs::path& from, const fs::path& to, const Camera& camera) {
  if (!write_png(to, read_grey_mask(from, camera))) throw Error(to.string(), "cannot write");
}

// A calibration states no image size: each camera's is that of its first image, else of its first mask;
// the reader's (the data set's usual size) where that file does not begin as a PNG.
void sizes_from_frames(Rig& rig, const std::vector<Frames>& frames, const fs::path& calibration) {
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const fs::path& first = frames[i].images.empty() ? frames[i].masks[0] : frames[i].images[0];
    if (const std::optional<cv::Size> size = png_size(first)) {
      rig.cameras[i].width = size->width;
      rig.cameras[i].height = size->height;
    }
  }
  check_rig(rig, calibration.string());
}

// The lowest point, along up, of the visual hull of one frame's masks, less half a cell: the hull sampled
// at the centres of a grid aligned with up (96 cells along it, 48 across, each 1/48 of the cameras' mean
// distance from their centre) around the cameras' centre. NaN when no sample is in the hull.
double hull_floor(const Rig& rig, const std::vector<cv::Mat>& masks) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Camera& c : rig.cameras) centre += c.centre() / double(rig.cameras.size());
  double radius = 0;
  for (const Camera& c : rig.cameras) radius += (c.centre() - centre).norm() / double(rig.cameras.size());
  const Eigen::Vector3d e1 = rig.up.unitOrthogonal(), e2 = rig.up.cross(e1);
  const int n = 48;
  const double step = radius / n;
  std::vector<Eigen::Vector3d> points;
  for (int k = -n; k < n; ++k)
    for (int i = -n / 2; i < n / 2; ++i)
      for (int j = -n / 2; j < n / 2; ++j)
        points.push_back(centre + step * ((i + 0.5) * e1 + (j + 0.5) * e2 + (k + 0.5) * rig.up));
  // Every camera votes, and a sample outside an image is carved: the dome's cameras all see the person.
  const std::vector<unsigned char> inside = in_visual_hull(rig.cameras, masks, points, 0, true);
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t p = 0; p < points.size(); ++p)
    if (inside[p]) lowest = std::min(lowest, rig.up.dot(points[p]) - 0.5 * step);
  return std::isfinite(lowest) ? lowest : std::numeric_limits<double>::quiet_NaN();
}

// The Tsinghua calibration puts the floor at the feet its README gives; where every camera has
// silhouettes, the floor is the lowest point of the first frame's visual hull, where the person stands.
void floor_from_silhouettes(Rig& rig, const std::vector<Frames>& frames) {
  if (rig.cameras.size() < 2) return; // one view says nothing about depth
  std::vector<cv::Mat> masks;
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    if (frames[i].masks.empty()) return;
    masks.push_back(read_grey_mask(frames[i].masks[0], rig.cameras[i]));
  }
  const double floor = hull_floor(rig, masks);
  if (!std::isfinite(floor)) return;
  rig.floor = floor;
  // The reader's comment says where its floor is on its last line.
  rig.comment = rig.comment.substr(0, rig.comment.rfind(";\n")) +
                ";\nthe floor is the lowest point of a coarse visual hull of the first frame's silhouettes";
}

void check_motion_name(const std::string& motion) {
  static const std::regex folder_name("[A-Za-z0-9_][A-Za-z0-9_.-]*");
  if (!std::regex_match(motion, folder_name) || motion == "mask" || motion == "cameras.yaml")
    throw UsageError("--motion must be a plain folder name (letters, digits, _ . -), not '" + motion + "'");
}

// Refuses to replace what --force does not allow; true when `capture` exists and must be replaced.
bool check_capture(const fs::path& capture, bool force) {
  std::error_code ec;
  const fs::path parent = capture.parent_path().empty() ? fs::path(".") : capture.parent_path();
  if (!fs::is_directory(parent, ec)) throw Error(capture.string(), "its parent folder does not exist");
  if (!fs::exists(fs::symlink_status(capture, ec))) return false;
  if (!fs::is_directory(fs::symlink_status(capture, ec)))
    throw Error(capture.string(), "exists and is not a folder");
  if (fs::is_empty(capture, ec)) return true;
  if (!force) throw Error(capture.string(), "exists and is not empty (--force replaces it)");
  return true;
}

// A folder that is removed unless it was kept.
struct TempFolder {
  fs::path path;
  bool kept = false;
  explicit TempFolder(fs::path p) : path(std::move(p)) {
    std::error_code ec;
    fs::remove_all(path, ec);
    if (!fs::create_directory(path, ec)) throw Error(path.string(), "cannot make folder: " + ec.message());
  }
  ~TempFolder() {
    std::error_code ec;
    if (!kept) fs::remove_all(path, ec);
  }
};

} // namespace

Dataset detect_dataset(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw Error(dir.string(), "no such folder");
  if (!fs::is_directory(dir, ec)) throw Error(dir.string(), "not a folder");
  std::vector<Dataset> found;
  // Names differ in case between copies of the same set (calibParamsI.txt, CalibParamsI.txt).
  const auto lower = [](std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char ch) { return std::tolower(ch); });
    return text;
  };
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = lower(entry.path().filename().string());
    if (!entry.is_regular_file(ec)) continue;
    if (name.ends_with("_par.txt")) found.push_back({DatasetLayout::middlebury, entry.path(), "static"});
    if (name.starts_with("calibparams") && name.ends_with(".txt"))
      found.push_back({DatasetLayout::tsinghua, entry.path(), "static"});
  }
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (lower(entry.path().filename().string()) == "calibration" && entry.is_directory(ec) &&
        fs::is_regular_file(entry.path() / "Camera1.Pmat.cal", ec))
      found.push_back({DatasetLayout::mit, entry.path(), "crane"});
  if (found.empty())
    throw Error(dir.string(), "unknown layout: no *_par.txt (Middlebury), calibParams*.txt (Tsinghua) or "
                                      "calibration/Camera1.Pmat.cal (MIT), in any case");
  if (found.size() > 1)
    throw Error(dir.string(), "ambiguous layout: " + found[0].calibration.filename().string() + " and " +
                                  found[1].calibration.filename().string());
  return found[0];
}

int import_dataset(const ImportOptions& o) {
  if (!o.motion.empty()) check_motion_name(o.motion);
  const Dataset set = detect_dataset(o.dataset);
  const std::string motion = o.motion.empty() ? set.motion : o.motion;
  const bool replace = check_capture(o.capture, o.force);

  Rig rig;
  switch (set.layout) {
  case DatasetLayout::middlebury: rig = read_middlebury_par(set.calibration.string()); break;
  case DatasetLayout::tsinghua: rig = read_tsinghua_calib(set.calibration.string()); break;
  case DatasetLayout::mit: rig = read_mit_calibration(set.calibration.string()); break;
  }
  // Links point at absolute paths, so that the capture may live anywhere.
  const fs::path dir = fs::canonical(o.dataset);
  const std::vector<Frames> frames = find_frames(set, dir, rig);
  const int count = check_frames(frames, rig, o.dataset);
  sizes_from_frames(rig, frames, set.calibration);
  if (set.layout == DatasetLayout::tsinghua) floor_from_silhouettes(rig, frames);

  const fs::path capture = fs::absolute(o.capture).lexically_normal();
  const fs::path name = capture.filename().empty() ? capture.parent_path().filename() : capture.filename();
  const fs::path target = capture.filename().empty() ? capture.parent_path() : capture;
  TempFolder temp(target.parent_path() / ("." + name.string() + ".gv-import-" + std::to_string(::getpid())));
  write_rig(rig, (temp.path / "cameras.yaml").string());
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const Camera& c = rig.cameras[i];
    const fs::path images = temp.path / motion / c.name, masks = temp.path / motion / "mask" / c.name;
    if (!frames[i].images.empty()) fs::create_directories(images);
    if (!frames[i].masks.empty()) fs::create_directories(masks);
    for (int f = 0; f < int(frames[i].images.size()); ++f)
      link(frames[i].images[f], images / (Capture::frame_name(f) + ".png"));
    for (int f = 0; f < int(frames[i].masks.size()); ++f) {
      const fs::path mask = masks / (Capture::frame_name(f) + ".png");
      if (set.layout == DatasetLayout::tsinghua)
        write_grey_mask(frames[i].masks[f], mask, c);
      else
        link(frames[i].masks[f], mask);
    }
  }

  std::error_code ec;
  if (replace) {
    const fs::path old = temp.path.string() + "-old";
    fs::rename(target, old, ec);
    if (ec) throw Error(target.string(), "cannot replace: " + ec.message());
    fs::rename(temp.path, target, ec);
    if (ec) {
      const std::string reason = ec.message();
      fs::rename(old, target, ec);
      throw Error(target.string(), "cannot replace: " + reason);
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(temp.path, target, ec);
    if (ec) throw Error(target.string(), "cannot write: " + ec.message());
  }
  temp.kept = true;
  note(std::to_string(rig.cameras.size()) + " cameras, " + std::to_string(count) + " frames of motion " + motion);
  return count;
}

} // namespace gv
