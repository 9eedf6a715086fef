#pragma once
// The visual hull (the paper's §3.1): the voxels whose centres project inside the silhouettes, carved
// coarse to fine so that the work grows with the surface, not the volume.
//
// Votes: a camera accepts a point that projects inside its mask and rejects one that projects inside its
// image but outside the mask. A point that projects outside the image or lies behind the camera is
// rejected too in a studio, whose cameras all see the whole capture volume; with outside_rejects off
// (--outside ignore) it gets no vote from that camera, for data sets whose object leaves the field of
// view of some cameras. A voxel is kept when at most N − K cameras reject it (K = --min-views, default N)
// and at least two accept it (one view alone says nothing about depth).
#include "libshared/camera.h"
#include "libshared/voxel_grid.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <vector>

namespace gv {

struct HullOptions {
  double voxel = 0.01;          // edge length, world units
  Eigen::AlignedBox3d box;      // empty: found from the cameras and silhouettes
  int min_views = 0;            // K; 0 means every camera
  int subsamples = 2;           // s: surface voxels are tested at s³ points, for a fractional occupancy
  bool outside_rejects = true;  // a point outside an image or behind its camera is rejected by it
};

// Masks: one 8-bit mask per camera (>= 128 = person), each of its camera's size.
VoxelGrid visual_hull(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks,
                      const HullOptions& options);

// The box that the silhouette cones' intersection fits in: a coarse conservative carve of a cube around
// the cameras (twice their spread), then of the bounds of what is left, one coarse cell larger.
// Empty when nothing is left.
Eigen::AlignedBox3d silhouette_box(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks,
                                   int min_views, bool outside_rejects);

// Whether each point is in the visual hull (1) or not (0), by the same votes at that one point: the
// carving's test of a sample, for a look at the hull on a grid of the caller's own (gv-import's floor of
// a data set, on a grid aligned with the set's up).
std::vector<unsigned char> in_visual_hull(const std::vector<Camera>& cameras, const std::vector<cv::Mat>& masks,
                                          const std::vector<Eigen::Vector3d>& points, int min_views,
                                          bool outside_rejects);

} // namespace gv
