#pragma once
// gv-import's stage: a public data set folder into a capture tree (DESIGN.md §3). The calibration is
// converted into cameras.yaml; the images and masks are linked, not copied, where they already are PNGs
// of the tree's kind.
#include <filesystem>
#include <string>

namespace gv {

enum class DatasetLayout { middlebury, tsinghua, mit };

struct Dataset {
  DatasetLayout layout;
  std::filesystem::path calibration; // the *_par.txt, calibParams*.txt or calibration/ folder
  std::string motion;                // the default motion name: "static", or "crane" for the MIT set
};

// Recognises a data set folder: Middlebury `*_par.txt`, Tsinghua `calibParams*.txt`, MIT
// `calibration/Camera1.Pmat.cal`. gv::Error(dir, ...) for anything else or more than one.
Dataset detect_dataset(const std::filesystem::path& dir);

struct ImportOptions {
  std::filesystem::path dataset;
  std::filesystem::path capture;
  std::string motion; // empty: the data set's default
  bool force = false; // replace a non-empty capture folder
};

// Builds the tree in a temporary folder beside `capture` and renames it into place at the end, so that
// a failure leaves nothing behind. Returns the number of frames per camera.
int import_dataset(const ImportOptions& options);

} // namespace gv
