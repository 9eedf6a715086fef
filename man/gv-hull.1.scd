gv-hull(1)

# NAME

gv-hull - the visual hull of one frame of a capture

# SYNOPSIS

*gv-hull* _CAPTURE_ *--motion* _M_ *--frame* _F_ *-o* _hull.vdb_ [_options_]

# DESCRIPTION

*gv-hull* carves the visual hull of frame _F_ of motion _M_ from the masks
_CAPTURE/M/mask/<camera>/F.png_ (255 = person; values from 128 up count as person) and the cameras of
_CAPTURE/cameras.yaml_. It works coarse to fine: cells of 16³ voxels are tested against each mask's
summed-area table and split only where the silhouette's edge crosses them, so the work grows with the
surface, not the volume.

A camera *accepts* a point that projects inside its mask and *rejects* one that projects inside its image
but outside the mask. A point that projects outside a camera's image or lies behind it is rejected by that
camera (*--outside reject*, right for a studio whose cameras all see the capture volume) or gets no vote
from it (*--outside ignore*, for data sets whose object leaves some fields of view). A voxel is kept when
at most N-K cameras reject it (K = *--min-views*, default every camera) and at least two accept it.

Surface voxels are tested at s×s×s points (*--subsamples*): the occupancy written is the fraction kept,
so that *gv-mc* places the surface between voxel centres. The carving box is found automatically from the
cameras and silhouettes (a conservative coarse carve of a cube twice the cameras' spread) unless *--box*
gives one.

The output is an OpenVDB file with one float grid, *occupancy*, whose transform holds the voxel size and
places voxel (0,0,0)'s centre; the file is written to a temporary name and renamed when complete.

# OPTIONS

*--motion* _M_, *--frame* _F_
	The frame to carve.

*-o, --output* _FILE_
	The volume to write (.vdb).

*--voxel* _METRES_
	Voxel edge length in metres (default 0.01); converted to the rig's units (cameras.yaml *units*).

*--box* _XMIN YMIN ZMIN XMAX YMAX ZMAX_
	Carve inside this box, in world units, instead of the automatic one.

*--min-views* _K_
	Keep a voxel that at most N-K cameras reject, so that one bad mask does not cut a limb.

*--subsamples* _S_
	Samples per axis in a surface voxel (1 to 8, default 2).

*--outside* _reject_|_ignore_
	What a camera says of a point outside its image or behind it (default reject).

*--threads* _N_, *--stats* _FILE_, *-q, --quiet*, *-v, --verbose*, *-h, --help*, *--version*
	As for every gv tool: worker threads (the output does not depend on them), timings and voxel counts
	as JSON, no warnings, notes, help, version.

# EXIT STATUS

*0* the volume was written; *1* bad input (a missing or malformed rig or mask, masks of the wrong size,
a camera count that differs from the rig, an empty hull); *2* bad usage.

# EXAMPLES

```
gv-hull capture --motion walk --frame 12 -o walk/0012.hull.vdb
gv-hull mit --motion crane --frame 0 --min-views 7 --voxel 0.008 -o crane0.vdb
```

# SEE ALSO

*gv-photohull*(1), *gv-mc*(1), *gv-key*(1), *gv-info*(1)
