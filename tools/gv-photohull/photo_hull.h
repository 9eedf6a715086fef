#pragma once
// The photo hull (the paper's §3.1): the visual hull carved by Generalized Voxel Coloring (Culbertson,
// Malzbender & Slabaugh 1999, GVC-IB) until every surface voxel is colour-consistent.
//
// A pass: the surface voxels (occupied, value >= 0.5, with a 6-neighbour that is not) are drawn into one
// item buffer per camera — every pixel whose centre lies in the convex projection of a voxel's cube names
// the nearest such voxel — so that visibility is exact for the current surface. The buffers persist: a
// pass redraws only the pixels that named a voxel just carved. Each voxel gathers the pixels that name it,
// inside the silhouette and off its rim only (a rim pixel mixes the person with the backdrop), and only
// in the views that face it: its normal, from the occupancy gradient, within 75.5° of the direction to
// the camera (a grazing view's footprint shows surface far from the voxel).
//
// A voxel seen by at least min_views cameras is carved when its views disagree: σ, the standard
// deviation across its views of each view's mean colour (the RMS over R, G, B, in 8-bit levels), above
// threshold + adaptive·σ_w, where σ_w is the pixels' standard deviation about their own view's mean
// (pooled over the views). Averaging per view first keeps texture finer than a voxel (a weave, a
// stripe's edge) from reading as disagreement. The adaptive term (the adaptive threshold of Slabaugh et
// al. 2004, "Methods for Volumetric Reconstruction of Visual Scenes") keeps the threshold low where the
// footprint is uniform — a phantom in front of plain cloth sees the same cloth at other shades — and
// raises it where the footprint straddles an edge, where the views' means differ on the true surface
// too. All the inconsistent voxels of a pass go at once; the passes repeat until one carves nothing or
// max_iterations is reached.
//
// How well cameras agree on a true surface differs between captures: gv-synth's cameras render one
// colour response, while real ones differ by a few per cent in gain and by a pixel in calibration, so
// that on the Tsinghua dome frame the median σ of the visual hull's surface is 8.9 levels against 1.2 on
// a gv-synth frame, and a threshold made for the one carves most of the other's body away (one true
// voxel carved exposes the inside, which no camera sees, and the carving runs on). The threshold is
// therefore at least `relative` times that median, measured on the first pass: the disagreement of
// this capture's cameras on its own surface sets the scale of what counts as disagreeing.
//
// Kept voxels keep the hull's fractional occupancy; each final surface voxel's mean colour is returned.
#include "libshared/camera.h"
#include "libshared/voxel_grid.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

namespace gv {

struct PhotoHullOptions {
  double threshold = 6;    // σ above which a voxel's colours disagree, 8-bit levels,
  double adaptive = 1;     // plus this many times σ_w, the pixels' own spread within each view
  double relative = 4;     // threshold at least this many times the median σ of the hull's surface (0: off)
  int min_views = 2;       // a voxel seen by fewer cameras is never carved
  int max_iterations = 64; // passes at most
};

struct PhotoHull {
  VoxelGrid grid;                      // the hull with the carved voxels at 0
  std::vector<Eigen::Vector3f> colour; // per voxel of grid, RGB in [0, 1]: the mean of the pixels that
                                       // see a final surface voxel, zero elsewhere
  int iterations = 0;                  // carving passes run
  bool converged = false;              // the last pass carved nothing (else max_iterations stopped it)
  double threshold = 0;                // the threshold used: options.threshold, or `relative` × median σ
  long carved = 0;                     // voxels carved in all
  long surface = 0;                    // final surface voxels
  long unseen = 0;                     // final surface voxels seen by no camera
};

// cameras, images (8-bit BGR) and masks (8-bit, >= 128 = person) in rig order, each of its camera's size.
// Throws gv::Error("", reason) for images or masks that do not fit the cameras, or for a hull that does
// not lie in these silhouettes (most of its voxels project outside some mask: a hull of another capture
// or frame); gv::UsageError for options out of range.
PhotoHull photo_hull(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& images,
                     const std::vector<cv::Mat>& masks, const VoxelGrid& hull, const PhotoHullOptions& options);

} // namespace gv
