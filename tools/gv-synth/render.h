#pragma once
// gv-synth's camera: the mesh rasterised (libshared/raster.h) over ss × ss samples a pixel, the actor's
// texture and Lambert shading with soft ambient light evaluated at every sample, the studio behind it
// with the actor's soft shadow on the floor, and seeded sensor noise. The true mask comes from the same
// samples: 255 where at least half of a pixel's samples hit the actor.
#include "libshared/camera.h"
#include "tools/gv-synth/actor.h"
#include "tools/gv-synth/studio.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace gv::synth {

// A soft round shadow on the floor: centre (x, y), radius and darkness in [0, 1].
struct Shadow {
  Eigen::Vector2d centre;
  double radius, darkness;
};

struct View {
  cv::Mat image; // 8-bit BGR
  cv::Mat mask;  // 8-bit, 255 = actor
};

// `posed` is pose_mesh's output (normals up to date, "material" present). Vertices are projected through
// camera.project, so a distorting lens bends the actor's outline as it bends the backdrop.
View render_view(const Camera& camera, const Backdrop& backdrop, const Actor& actor, const Mesh& posed,
                 const std::vector<Shadow>& shadows, std::uint64_t noise_seed, int supersampling = 3);

} // namespace gv::synth
