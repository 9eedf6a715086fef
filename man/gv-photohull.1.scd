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
such voxel, so visibility is exact for the current surface. The buffers are kept from pass to pass and
only the pixels that named a voxel just carved are redrawn. A voxel gathers the pixels that name it,
inside the silhouettes and off their rims only (a rim pixel mixes the person with the backdrop), in the
cameras that face it (more than 14.5° from its tangent plane, the
plane found from the occupancy around it; a grazing view's footprint shows surface far from the voxel).

A voxel seen by at least *--min-views* cameras is carved when their colours disagree: when σ, the
standard deviation across the cameras of each camera's mean colour (the RMS over R, G and B, in 8-bit
levels), exceeds *--threshold* plus *--adaptive* times σ\_w, the standard deviation of the pixels about
their own camera's mean (pooled over the cameras). Averaging each camera's pixels first keeps texture
finer than a voxel from reading as disagreement. The adaptive term (the adaptive threshold of Slabaugh
et al., "Methods for Volumetric Reconstruction of Visual Scenes", 2004) keeps the threshold low where a
voxel's footprint is uniform, as on plain cloth, where a phantom voxel sees the same cloth at different
shades, and raises it where the footprint straddles an edge of the texture, where the cameras' means
differ on the true surface too. Every inconsistent voxel of a pass goes at once; the passes repeat until
one carves nothing, or *--iterations* passes have run (a warning then says so).

Kept voxels keep the hull's fractional occupancy. The output is an OpenVDB file with the *occupancy*
float grid and a *colour* grid (RGB, 0 to 1, the images' values over 255) holding the mean colour of each
surface voxel; it is written to a temporary name and renamed when complete.

The defaults were chosen on *gv-synth* captures (10 cameras, 720×576, 1 cm voxels, true masks): with
a threshold of 5 the carving of an idle frame no longer stops within 64 passes, as it digs into the true
surface, while a threshold of 20 with no adaptive term leaves most of the hull's false concavity fillers
(the mean distance from the mesh to the true surface is 10.4 mm on that frame, 7.8 mm with the
defaults).

Real cameras agree less than *gv-synth*'s: their colour responses differ by a few per cent and their
calibration by a pixel, so that on the Tsinghua dome frame (20 cameras) the median σ of the visual
hull's surface is 8.9 levels against 1.2 on a *gv-synth* frame, and a threshold of 6 carves 95 % of
the hull (one true voxel carved exposes the inside, which no camera sees, and the carving runs on).
The threshold is therefore raised to at least *--relative* times that median, measured on the first
pass; on *gv-synth* frames it stays 6. On the Tsinghua frame it becomes 35, carves 0.2 % of the 1 cm
hull, and the coloured mesh seen through each camera left out of its colouring gains 0.18 dB over the
visual hull's (20.14 against 19.96 dB); on the Middlebury temple (49) it carves 0.6 % and leaves the
columns whole (17.35 against 17.43 dB), where a fixed 25 cuts them (16.37 dB)
(*scripts/bench-reconstruction*).

# OPTIONS

*--motion* _M_, *--frame* _F_
	The frame to refine.

*-o, --output* _FILE_
	The volume to write (.vdb).

*--threshold* _T_
	Carve a voxel whose cameras' mean colours have a standard deviation above _T_ 8-bit levels plus
	the adaptive term (default 6).

*--adaptive* _A_
	Raise the threshold by _A_ times the pixels' standard deviation within each camera (default 1;
	0 gives a fixed threshold).

*--relative* _R_
	Raise the threshold to at least _R_ times the median σ of the visual hull's surface voxels, the
	disagreement of this capture's cameras on a true surface (default 4; 0 keeps *--threshold* as it
	is).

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
