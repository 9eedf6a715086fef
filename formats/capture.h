#pragma once
// A capture tree (DESIGN.md §3):
//   DIR/cameras.yaml
//   DIR/<motion>/<camera>/<frame>.png      frames as PNG sequences (frame = 4 digits, 0000.png), or as
//                                          .jpg, .tif, .dpx or .exr (formats/frame_image.h)
//   DIR/<motion>/<camera>.{avi,mkv,mp4}    or one video file per camera, decoded with libav
//   DIR/<motion>/mask/<camera>/<frame>.png masks, 8-bit, 255 = person (values >= 128 count as person)
#include "formats/rig.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace gv {

class Capture {
public:
  // Reads DIR/cameras.yaml; throws gv::Error when it is missing or bad.
  explicit Capture(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  const Rig& rig() const { return rig_; }
  // Motions present (folders holding a camera's folder, video or masks), sorted.
  std::vector<std::string> motions() const;
  // Number of frames of a motion (from the first camera's sequence, video, or else masks); throws when
  // unknown.
  int frame_count(const std::string& motion) const;

  // 8-bit BGR image of a camera at a frame, checked against the camera's size.
  cv::Mat image(const std::string& motion, int camera, int frame) const;
  // 8-bit single-channel mask (0 or 255 after thresholding at 128), checked against the camera's size.
  cv::Mat mask(const std::string& motion, int camera, int frame) const;
  // Every camera's image or mask of a frame, in rig order, decoded in parallel on --threads workers; of
  // several bad ones the first camera's error is thrown, whatever the timing. Camera `skip` stays empty.
  std::vector<cv::Mat> images(const std::string& motion, int frame, int skip = -1) const;
  std::vector<cv::Mat> masks(const std::string& motion, int frame) const;

  // The frame's image file, or the camera's video file when the motion has no sequence for it.
  std::filesystem::path image_path(const std::string& motion, int camera, int frame) const;
  std::filesystem::path mask_path(const std::string& motion, int camera, int frame) const;

  // "0007" for 7.
  static std::string frame_name(int frame);
  // FOLDER/0007.png, else the frame in another format that the folder holds, else empty.
  static std::filesystem::path frame_file(const std::filesystem::path& folder, int frame);

private:
  struct Videos;
  // DIR/<motion>/<camera>.{avi,mkv,mp4}, or empty when there is none.
  std::filesystem::path video_path(const std::string& motion, int camera) const;

  std::filesystem::path dir_;
  Rig rig_;
  std::shared_ptr<Videos> videos_; // open decoders, shared by copies

};

} // namespace gv
