gv-sphmap(1)

# NAME

gv-sphmap - map a closed genus-0 mesh one-to-one onto the unit sphere

# SYNOPSIS

*gv-sphmap* [_options_] _MESH_ *-o* _SPHERE.ply_

# DESCRIPTION

*gv-sphmap* computes a bijective spherical parameterization of a closed, manifold, genus-0 triangle mesh
after Praun & Hoppe (2003), as Starck, Miller & Hilton use it (§3.2): the mesh is simplified to a
tetrahedron by quadric edge collapses (a progressive mesh), the tetrahedron is put on the unit sphere, and
the collapses are undone one vertex split at a time. Each new vertex goes to the centroid of the spherical
kernel of its 1-ring (found in the gnomonic projection about the ring's centre), so that no spherical
triangle ever flips.

Every time the mesh has grown by *--growth*, and once more at full resolution, the vertices are moved to
lower the L2 stretch of the current mesh (Sander et al. 2001, as Praun & Hoppe optimise it), each move kept
inside the vertex's kernel. At a coarse level each face stands for the surface of the vertices collapsed
into its corners. This gives every part of the surface room on the sphere in proportion to its area before
its finer vertices arrive, which is what lets narrow limbs survive; on meshes with evenly spaced vertices,
such as marching-cubes output, it is also what makes the sampling density of the paper's Eq. 1 uniform.
At full resolution the energy is by default the L4 norm of the stretch (*--final-norm*), which weighs the
most stretched faces more: where the map stretches the surface most, a geometry image's samples lie
furthest apart, and there, in the folds between the limbs and the body, its surface cuts corners.

The stretch also counts how fast the surface turns (Sander et al. 2002's signal-specialised stretch, the
signal being the surface with its normal): each face's edges are measured as if the face carried its corner
normals scaled by a length, *--normal-weight* times the square root of the surface's area, besides its
positions. A face across which the normal turns then counts as larger than it is and gets more of the
sphere, so that a geometry image puts more samples where a flat cell would cut across the surface, as in
the folds between the limbs and the body. With the default 0.1 the geometry
image of the 93k-face person at 255² comes 4-5 dB closer to the mesh than without it, that of the bunny
at 257² 2 dB; *--normal-weight 0* gives the purely geometric stretch.

Sweeps of the paper's density energy itself (Eqs. 2-3 with D0 = 1) may follow
(*--density-sweeps*); they are off by default, the stretch optimisation alone giving a density spread
(max/min) below that of Hoppe's stretch-optimal maps on the bunny.

Orientation tests subtract a corner first, so that their rounding error scales with the triangle and even
spherical triangles of 1e-17 sr are judged right.

The output is the input mesh as binary PLY with the embedding attached as the per-vertex "sphere"
property (sx sy sz), which *gv-remesh* reads. With *--sphere-only* it is an ordinary PLY whose vertices
are the unit-sphere positions, for viewing.

A mesh that is not closed, not manifold, not one component or not of genus 0 is refused with the numbers
found ("genus 1", "2 boundary loops", "2 components"). *--repair* keeps the largest component and closes
holes of at most *--max-hole* edges with a fan, and says what it changed.

The result does not depend on *--threads*: vertices are moved colour by colour of a vertex colouring.

# OPTIONS

*-o, --output* _FILE_
	The output PLY (required).

*--sphere-only*
	Write the embedding as the mesh's positions instead of as the "sphere" property.

*--repair*
	Keep the component with the most faces and close small holes before mapping.

*--max-hole* _N_
	With *--repair*, close holes of at most _N_ edges (default 64).

*--growth* _F_
	Optimise the stretch whenever the number of vertices has grown by the factor _F_ (default 1.5).

*--level-sweeps* _N_
	Stretch sweeps at each of those levels (default 5).

*--final-sweeps* _N_
	Stretch sweeps at full resolution (default 20).

*--final-norm* _P_
	The norm of the stretch minimised at full resolution: 2, the L2 stretch, or 4, its L4 norm
	(default 4).

*--normal-weight* _W_
	The length that turns the change of the surface normal across a face into stretch, as a fraction of
	the square root of the surface's area; 0 leaves the geometric stretch alone (default 0.1).

*--density-sweeps* _N_
	Sweeps of the density energy (Eq. 2, D0 = 1) after the stretch optimisation (default 0).

*--epsilon* _E_
	A sweep in which no vertex moves further than _E_ ends the optimisation: _E_ times the distance to
	its nearest neighbour for the stretch, _E_ on the unit sphere for the density (default 1e-4).

*-q, --quiet*, *-v, --verbose*, *--threads* _N_, *--stats* _FILE_, *-h, --help*, *--version*
	The options every gv tool shares. *--stats* writes the timings and the map's quality: flipped
	faces, signed area over 4π, the spread of the sampling density (max/min and coefficient of
	variation), the L2 stretch (Sander et al., 1 is ideal) and the smallest spherical triangle's area;
	with wall seconds ("seconds") and CPU seconds of all threads ("cpu_seconds") for each phase:
	simplify, refine (the vertex splits with the stretch optimisation of each level), final_stretch
	and density, and the number of final stretch sweeps done.

# EXIT STATUS

*0*
	The map was written.

*1*
	The input could not be read or is not a closed genus-0 surface; nothing was written.

*2*
	Bad usage.

# EXAMPLES

Map one frame's mesh and look at the embedding:

```
gv-sphmap mesh.ply -o sphere.ply
gv-sphmap --sphere-only mesh.ply -o embedding.ply
```

Map a scan with a small hole and a speck of noise:

```
gv-sphmap --repair scan.obj -o sphere.ply
```

# SEE ALSO

*gv-mc*(1), *gv-remesh*(1), *gv-info*(1)
