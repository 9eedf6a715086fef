#pragma once
// Material coordinates for the image of a reconstructed surface, taken from the frame's true surface
// (gv-synth's truth/<motion>/<frame>.ply): each pixel takes the material coordinate of the nearest point
// of the true surface, interpolated in the true triangle that holds it. A pixel farther than `far` from
// the truth (a phantom of the visual hull, which no true point explains) still takes the nearest one, but
// its distance, kept in the channel M.distance, marks it, and it is counted apart.
#include "formats/geometry_image.h"
#include "formats/mesh.h"

namespace gv::remesh {

struct TruthMaterial {
  long far = 0;          // pixels (mirrored border pixels each once per pixel) farther than `far`
  double mean_distance = 0; // over the pixels within `far`, world units
};

// Sets the channels M.X M.Y M.Z and M.distance of `image`. Throws gv::Error(path, …) when `truth` has no
// "material" property (no M) or no faces.
TruthMaterial material_from_truth(GeometryImage& image, const MeshArrays& truth, const std::string& path,
                                  double far = 0.02);

} // namespace gv::remesh
