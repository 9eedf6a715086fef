gv-mc(1)

# NAME

gv-mc - the surface of a volume as a closed, smoothed mesh

# SYNOPSIS

*gv-mc* _VOLUME.vdb_ *-o* _mesh.ply_ [_options_]

# DESCRIPTION

*gv-mc* extracts the iso-surface of a volume's *occupancy* grid (as written by *gv-hull* or
*gv-photohull*) by Marching Cubes. Its case table is derived from one rule on every cube face - corners
inside the surface that touch only diagonally are kept apart - which both cubes sharing a face apply
alike, so the surface is closed, oriented and manifold without the ambiguity tests of the classic table.
Voxels outside the grid count as empty, so the surface always closes. The vertex on a voxel edge is
placed by linear interpolation of the (fractional) occupancy, at least 1% of the edge from either end, so
no face collapses.

Only the largest connected component is kept. It is smoothed by Taubin's method - a Laplacian step with
factor *--lambda* followed by an inflating step with factor *--mu* - which removes the voxel staircase
without shrinking the surface, and written as binary PLY with outward vertex normals. *gv-info* reports
its genus; a genus other than 0 is also reported here as a warning, since *gv-sphmap* needs genus 0.

# OPTIONS

*-o, --output* _FILE_
	The mesh to write (.ply), atomically.

*--iso* _VALUE_
	Iso value of the occupancy (default 0.5).

*--smooth* _N_
	Taubin iterations (default 10; 0 leaves the marching-cubes surface as it is).

*--lambda* _L_, *--mu* _M_
	Taubin's factors (defaults 0.5 and -0.53).

*--threads* _N_, *--stats* _FILE_, *-q, --quiet*, *-v, --verbose*, *-h, --help*, *--version*
	As for every gv tool: worker threads (the output does not depend on them), timings and counts as
	JSON, no warnings, notes (such as how many small components were left out), help, version.

# EXIT STATUS

*0* the mesh was written; *1* bad input (a missing, truncated or foreign volume, no occupancy grid, no
surface at the iso value); *2* bad usage.

# EXAMPLES

```
gv-mc walk/0012.hull.vdb -o walk/0012.ply
gv-mc photo.vdb --smooth 0 -o raw.ply
```

# SEE ALSO

*gv-hull*(1), *gv-photohull*(1), *gv-sphmap*(1), *gv-info*(1), *gv-diff*(1)
