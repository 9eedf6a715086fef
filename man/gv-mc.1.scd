gv-mc(1)

# NAME

gv-mc - the surface of a volume as a closed, smoothed mesh

# SYNOPSIS

*gv-mc* _VOLUME.vdb_ *-o* _mesh.ply_ [*--capture* _DIR_ *--motion* _M_ *--frame* _F_] [_options_]

# DESCRIPTION

*gv-mc* extracts the iso-surface of a volume's *occupancy* grid (as written by *gv-hull* or
*gv-photohull*) by Marching Cubes. Its case table is derived from one rule on every cube face - corners
inside the surface that touch only diagonally are kept apart - which both cubes sharing a face apply
alike, so the surface is closed, oriented and manifold without the ambiguity tests of the classic table.
Voxels outside the grid count as empty, so the surface always closes. The vertex on a voxel edge is
placed by linear interpolation of the (fractional) occupancy, at least 1% of the edge from either end, so
no face collapses.

Before meshing, the occupancy's largest solid component is made a topological ball, so that its
surface has genus 0, as *gv-sphmap* needs. A visual hull is often not: where an arm hangs near the body,
the silhouettes leave ghost bridges between arm and torso, and each closes a handle. From the deepest
voxel of the component (by distance to the background), voxels are added back in order of decreasing
depth, each only if it is a simple point - adding it changes neither the number of components nor of
tunnels or cavities (Bertrand & Malandain 1994), for the connectivity that the case table implies (6 for
the solid, 18 for the background). The fronts of the growth meet last where the solid is thinnest, so a
handle is cut there, one or two voxels thick, which is where a ghost bridge is. Where the cut is thin
(a web at most about three voxels thick), the ends it leaves are taken back for up to three voxels,
as long as the solid gets no deeper, since they are ghost surface too. Cavities inside the component
are filled. The voxels left out are set empty and those filled set full; every other voxel,
and so every volume whose largest component is already a ball, is meshed exactly as it was. *-v* says
how many voxels were cut and filled; *--stats* records them (*genus0_removed_voxels*,
*genus0_added_voxels*).

Only the largest connected component is kept. It is smoothed by Taubin's method - a Laplacian step with
factor *--lambda* followed by an inflating step with factor *--mu* - which removes the voxel staircase
without shrinking the surface, and written as binary PLY with outward vertex normals. *gv-info* reports
its genus; a genus other than 0 (with *--keep-topology*) is also reported here as a warning, since
*gv-sphmap* needs genus 0.

# OPTIONS

*-o, --output* _FILE_
	The mesh to write (.ply), atomically.

*--iso* _VALUE_
	Iso value of the occupancy (default 0.5).

*--smooth* _N_
	Taubin iterations (default 10; 0 leaves the marching-cubes surface as it is).

*--lambda* _L_, *--mu* _M_
	Taubin's factors (defaults 0.5 and -0.53).

*--capture* _DIR_ *--motion* _M_ *--frame* _F_
	Colour the vertices from the capture tree's camera images of that frame: each vertex blends the
	cameras in which it is visible (a depth buffer of the mesh itself), weighted by the cosine between
	its normal and the direction to the camera, as the paper's §3.1 describes. A vertex that no camera
	sees takes the mean colour of its seen neighbours, spread ring by ring. *--stats* records
	*vertices_seen*.

*--keep-topology*
	Mesh the occupancy as it is, handles and cavities included, without the genus-0 repair (for a
	surface whose handles are real, or to see what the repair changed).

*--threads* _N_, *--stats* _FILE_, *-q, --quiet*, *-v, --verbose*, *-h, --help*, *--version*
	As for every gv tool: worker threads (the output does not depend on them), timings and counts as
	JSON, no warnings, notes (such as how many small components were left out), help, version.

# EXIT STATUS

*0* the mesh was written; *1* bad input (a missing, truncated or foreign volume, no occupancy grid, no
surface at the iso value); *2* bad usage.

# EXAMPLES

```
gv-mc walk/0012.hull.vdb -o walk/0012.ply
gv-mc walk/0012.photo.vdb --capture capture --motion walk --frame 12 -o walk/0012.ply
gv-mc photo.vdb --smooth 0 -o raw.ply
gv-mc -v hull.vdb --stats mc.json -o mesh.ply
gv-mc hull.vdb --keep-topology -o as-carved.ply
```

# SEE ALSO

*gv-hull*(1), *gv-photohull*(1), *gv-sphmap*(1), *gv-info*(1), *gv-diff*(1)
