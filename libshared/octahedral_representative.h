#pragma once
// The seam rule of the octahedral image (octahedral.h): of the pixels that are one point of the sphere,
// the one whose value all of them take. That is the smaller index of a mirror pair (octahedral_mirror)
// and pixel 0 for the four corners; a pixel off the border stands for itself. Quantising, filtering or
// sampling that one pixel and copying it (mirror_sync.h) keeps the seam identities exact.
namespace gv {

int octahedral_representative(int index, int N);

} // namespace gv
