#pragma once
// Topology repair of an occupancy before Marching Cubes: the largest solid component becomes a digital
// ball, so that its surface is genus 0, as gv-sphmap needs (the paper's §3.2 only captures motions whose
// surface is genus 0; the visual hull of an arm near the body is not: the silhouettes leave ghost bridges
// between arm and torso, each a handle).
//
// Topology-controlled growth (Bertrand & Malandain 1994; the region growing of Han, Xu & Prince 2002):
// from the deepest voxel of the solid, voxels are added in order of decreasing depth (chamfer distance to
// the background), each only if it is a simple point, whose addition changes neither the number of
// components nor of tunnels or cavities. A handle closes where the two fronts meet, and the fronts meet
// last where the solid is thinnest, so the voxels left out cut each handle at its thinnest, which is
// where a ghost bridge is. Cavities are filled: they count as solid, deep inside it.
//
// The connectivity is the one gv-mc's case table implies: 6 for the solid (corners that touch diagonally
// are kept apart) with 18 for the background (the table keeps two background corners apart across a cube
// diagonal), so a digital ball meshes as a sphere.
#include "libshared/voxel_grid.h"

namespace gv {

struct GenusZeroReport {
  long removed = 0; // voxels of the largest component set empty: the cuts of its handles
  long added = 0;   // empty voxels set full: its cavities
};

// Repairs grid in place, with voxels above iso as the solid. Voxels left out become 0, voxels filled
// become 1; every other voxel keeps its value, so a volume whose largest component is already a ball
// is left exactly as it was. Other components are left alone (gv-mc keeps only the largest).
GenusZeroReport make_genus_zero(VoxelGrid& grid, float iso);

// Whether adding (or removing) the centre of a 3×3×3 neighbourhood keeps the topology of the solid for
// the (6, 18) connectivity. Bit (dz + 1)·9 + (dy + 1)·3 + (dx + 1) of `solid` is the voxel at offset
// (dx, dy, dz); the centre bit (13) is ignored.
bool is_simple_6_18(unsigned solid);

} // namespace gv
