gv-diff(1)

# NAME

gv-diff - compare two meshes, geometry images or geometry videos and grade the difference

# SYNOPSIS

*gv-diff* [*--fail* _X_] [*--warn* _X_] [*--fail-rms* _X_] [*--fail-psnr* _DB_] [*--fail-P* _X_] [*--fail-N* _X_] [*--fail-RGB* _X_] [*--json*] [_options_] _A_ _B_

# DESCRIPTION

*gv-diff* compares a file _B_ with a reference _A_ of the same kind, prints a few figures as
_key: value_ lines on stdout, and grades the difference in its exit status, like OpenImageIO's *idiff*:
a figure beyond a *--warn* threshold is a warning, beyond a *--fail* threshold a failure. The golden
tests of every gv tool compare their PLY, EXR and AVI outputs through it. The kind is chosen by the
extension.

*Meshes* (.ply, .obj, .off): the symmetric surface distance. The vertices of each mesh, and as many
points as it has faces spread over them in proportion to their area (so that the large triangles of a coarse
mesh count; the points are placed deterministically, without random numbers), are measured against the
other mesh's surface, exactly, through a bounding-box tree of its triangles. Reported: *rms*, *mean* and
*hausdorff* (the larger of the two directions; with *-v*, *a_to_b.\** and *b_to_a.\** give each), in the files' units
(metres for gv's files) and as a percentage of _A_'s bounding-box diagonal, and *psnr* =
20·log10(diagonal / rms) in dB, the measure of Hoppe's geometry-image papers (*inf* for identical
surfaces). The vertex and face counts are reported when they differ. When both meshes have the same
vertices and faces, *vertex_max* is the largest distance between corresponding vertices (reported, not
graded); identical positions then need no distance queries at all. The per-vertex properties *sphere*
(the spherical embedding) and *material* (gv-synth's ground truth) are compared as *sphere_max* and
*material_max* when both meshes have them, and graded with *--fail*/*--warn*.

*Geometry images* (.exr): the maximum absolute difference and the RMS of each channel of the position
(P), normal (N) and colour (RGB) groups, each group graded by its own threshold (*--fail-P*, *--fail-N*,
*--fail-RGB*) or else by *--fail*; *P.psnr* uses _A_'s bounding-box diagonal as the peak. Images of
different sizes, or where only one has normals or colours, are not comparable.

*Geometry videos* (.avi): the PSNR of the positions (peak: the clip's bounding-box diagonal) and of the
colours (peak: full scale) of every frame, and the worst frame's, graded by *--fail-psnr* and
*--warn-psnr*; the maximum position and colour differences are graded as for images. Videos of different
frame counts or sizes are not comparable.

Other files (YAML, JSON, text) are compared byte for byte by the golden runner itself; *gv-diff* reports
them as an unsupported kind.

Without any threshold on the command line, any difference beyond 1e-6 fails. Where *--warn* is larger
than *--fail*, failure wins.

# OPTIONS

*--fail* _X_, *--warn* _X_
	Thresholds on the Hausdorff distance of meshes (in metres) and on the maximum absolute difference
	of every channel group of geometry images and videos.

*--fail-rms* _X_, *--warn-rms* _X_
	Thresholds on the symmetric RMS surface distance of meshes (metres), and on the RMS of the P
	channels of geometry images.

*--fail-psnr* _DB_, *--warn-psnr* _DB_
	Thresholds on the PSNR: a PSNR below them fails or warns. For meshes and geometry images the
	position PSNR, for videos both the position and the colour PSNR of the worst frame.

*--fail-P* _X_, *--warn-P* _X_, *--fail-N* _X_, *--warn-N* _X_, *--fail-RGB* _X_, *--warn-RGB* _X_
	Thresholds on the maximum absolute difference of one channel group (position, normal, colour),
	in place of *--fail*/*--warn* for that group.

*--samples* _N_
	Points sampled on each mesh's faces besides its vertices (default: as many as it has faces; 0
	measures the vertices only).

*--json*
	Print the figures as one JSON object instead of _key: value_ lines (an infinite PSNR is null).

*-q, --quiet*
	Print nothing; the exit status alone tells the result.

*-v, --verbose*
	Print the figures of each direction too (_a_to_b.\*_, _b_to_a.\*_).

*--threads* _N_, *--stats* _FILE_, *-h, --help*, *--version*
	As for every gv tool: *--threads* bounds the workers of the distance queries (the figures do not
	depend on it); *--stats* writes the figures and the timings (seconds: read, distance, total) as JSON.

# EXIT STATUS

*0*
	The files are the same within the *--warn* thresholds.

*1*
	A file could not be read, or is of no kind gv-diff compares (one line _gv-diff: FILE: reason_ on
	stderr).

*2*
	Bad usage.

*3*
	Warning: a figure is beyond its *--warn* threshold but within *--fail*.

*4*
	Failure: a figure is beyond its *--fail* threshold.

*5*
	Not comparable: different kinds, image sizes, channel sets, frame counts, or a mesh without faces.

# EXAMPLES

Compare a reconstruction with the true surface, warning beyond 5 mm and failing beyond 2 cm:

```
gv-diff --warn 0.005 --fail 0.02 truth/walk/0000.ply walk/mesh/0000.ply
```

Check that a geometry image survives a geometry video within the 16-bit step:

```
gv-diff --fail-P 1e-4 --fail-N 2e-3 --fail-RGB 2e-3 frame.exr decoded/0000.exr
```

Grade an encoded clip by its worst frame:

```
gv-diff --warn-psnr 80 --fail-psnr 60 walk.avi walk-reencoded.avi
```

# SEE ALSO

*gv-info*(1), *gv-video*(1), *gv-remesh*(1), *gv-mc*(1), *idiff*(1)
