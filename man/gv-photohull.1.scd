gv-photohull(1)

# NAME

gv-photohull - the photo hull of one frame: its visual hull carved where the cameras disagree

# SYNOPSIS

*gv-photohull* _CAPTURE_ *--motion* _M_ *--frame* _F_ _hull.vdb_ *-o* _photo.vdb_ [_options_]

# DESCRIPTION

*gv-photohull* refines the visual hull that *gv-hull* carved for frame _F_ of motion _M_ into a
colour-consistent photo hull by Generalized Voxel Coloring (Culbertson, Malzbender and Slabaugh 1999,
the item-buffer variant), as in the paper's §3.1. It reads the images _CAPTURE/M/<camera>/F.png_, the
masks _CAPTURE/M/mask/<camera>/F.png_ and the cameras of _CAPTURE/cameras.yaml_.

In each pass, the surface voxels (occupied, with a face neighbour that is not) are drawn into one item
buffer per camera: every pixel whose centre falls in the projection of a voxel's cube names the nearest
such voxel, so visibility is exact for the current surface. A voxel gathers the pixels that name it,
inside the silhouettes only, in the cameras that face it (more than 14.5° from its tangent plane, the
plane found from the occupancy around it; a grazing view's footprint shows surface far from the voxel).
Each camera's pixels are averaged first, so that texture finer than a voxel does not read as
disagreement; a voxel seen by at least *--min-views* cameras whose mean colours have a standard
deviation across the cameras (the RMS over R, G and B, in 8-bit levels) above *--threshold* is carved.
Every inconsistent voxel of a pass goes at once; the passes repeat with fresh item buffers until one
carves nothing, or *--iterations* passes have run (a warning then says so).

Kept voxels keep the hull's fractional occupancy. The output is an OpenVDB file with the *occupancy*
float grid and a *colour* grid (RGB, 0 to 1, the images' values over 255) holding the mean colour of each
surface voxel; it is written to a temporary name and renamed when complete.

The default threshold was chosen on *gv-synth* captures: below it the carving eats into the true surface
where the actor's weave varies within a voxel's footprint; above it the hull's false concavity fillers
survive.

# OPTIONS

*--motion* _M_, *--frame* _F_
	The frame to refine.

*-o, --output* _FILE_
	The volume to write (.vdb).

*--threshold* _T_
	Carve a voxel whose cameras' mean colours have a standard deviation above _T_ 8-bit levels
	(default 20).

*--min-views* _K_
	Never carve a voxel seen by fewer than _K_ cameras (default 2).

*--iterations* _N_
	Carving passes at most (default 64).

*--threads* _N_, *--stats* _FILE_, *-q, --quiet*, *-v, --verbose*, *-h, --help*, *--version*
	As for every gv tool: worker threads (the output does not depend on them), timings and voxel counts
	as JSON, no warnings, notes, help, version.

# EXIT STATUS

*0* the volume was written; *1* bad input (a missing or malformed rig, image, mask or hull, a hull that
does not fit the frame's silhouettes, a frame the capture lacks, every voxel carved); *2* bad usage.

# EXAMPLES

```
gv-hull capture --motion walk --frame 12 -o walk/0012.hull.vdb
gv-photohull capture --motion walk --frame 12 walk/0012.hull.vdb -o walk/0012.photo.vdb
gv-mc walk/0012.photo.vdb -o walk/0012.ply --capture capture --motion walk --frame 12
```

# SEE ALSO

*gv-hull*(1), *gv-mc*(1), *gv-synth*(1), *gv-info*(1)
