gv-video(1)

# NAME

gv-video - encode geometry images as a geometry video (AVI, FFV1), or decode one

# SYNOPSIS

*gv-video encode* _FRAME.exr_... *-o* _CLIP.avi_ [*--fps* _F_] [*--paper*] [_options_]

*gv-video decode* _CLIP.avi_ *-o* _DIR/%04d.exr_ [*--start-number* _N_] [_options_]

# DESCRIPTION

A geometry video holds a clip of geometry images (OpenEXR, square, in the octahedral layout; see
*gv-remesh*(1)) losslessly compressed with FFV1 in an AVI file, as in Starck, Miller & Hilton's
video-based characters. It has two video streams of the images' size: *geometry*, the positions
quantised per axis, and *colour*, 8 bits per channel (black when the images have none). Normals are
not stored: *decode* recomputes them from the decoded positions over the file's triangulation, across
the octahedral seams.

By default each position channel is quantised to 16 bits over the clip's bounding box: the step along
an axis is its extent / 65535 (about 0.03 mm for a 2 m person). With *--paper*, the paper's 24 bits a
pixel: 8 bits per axis at a fixed 1 cm step from the box's lower corner, which needs the clip to fit
in 2.55 m along every axis. Decoding gives back every position within half a step and the 8-bit colours
exactly; the pixels that the octahedral border identifies with each other are stored once, so the seam
identities hold exactly after decoding.

The quantisation (bits, origin, step per axis, size, subdivision level, frame rate, frame count, units)
is a compact JSON object in the AVI's comment tag, which *ffprobe -show_format* shows as
_TAG:comment_. Same frames, same bytes, whatever *--threads*.

*encode* reads the frames twice, one at a time (first their bounding box, then the encoding), so
memory does not grow with the clip. It writes a temporary file beside _CLIP.avi_ and renames it when
done. Every unreadable frame, and every frame whose size differs from the first's, is named before it
fails.

*decode* writes one EXR per frame, _DIR/%04d.exr_ numbered from *--start-number*, each atomically;
if the video turns out damaged or truncated, the frames already written are removed.

# OPTIONS

*-o, --output* _PATH_
	*encode*: the geometry video to write. *decode*: the frames' path, a pattern with exactly one
	integer conversion (*%d*, *%4d*, *%04d*), ending in *.exr*; the folder must exist.

*--fps* _F_
	*encode*: the frame rate stored in the video (default 25).

*--paper*
	*encode*: 8 bits per axis at 1 cm instead of 16 bits over the bounding box.

*--start-number* _N_
	*decode*: the number of the first frame (default 0).

*-q, --quiet*
	No warnings and no progress.

*-v, --verbose*
	Notes on stderr: the frame count, size and quantisation step in mm. *-vv* also shows libav's
	messages.

*--threads* _N_
	Threads of the FFV1 encoder and decoder (0: one per core). The output does not depend on it.

*--stats* _FILE_
	Write the timings (scan, encode, decode), frame count, bits, steps in mm and the file's bytes as JSON.

*-h, --help*, *--version*
	Show the usage or the version.

# EXIT STATUS

*0*
	Success.

*1*
	Bad input: a missing, empty, truncated or damaged file, an EXR that is no geometry image, frames of
	different sizes, an AVI that is no gv geometry video, a clip too large for *--paper*. One line
	_gv-video: FILE: reason_ per problem on stderr, and no output left behind.

*2*
	Bad usage: an unknown option, no subcommand, a bad *-o* pattern.

# EXAMPLES

Encode a clip, look at its header, decode it again:

```
gv-video encode walk/gim/*.exr -o walk.avi
ffprobe -v quiet -show_format walk.avi | grep comment
gv-video decode walk.avi -o decoded/%04d.exr
gv-diff walk/gim/0000.exr decoded/0000.exr
```

The paper's 24 bit/pixel mode at 30 frames a second:

```
gv-video encode --paper --fps 30 frames/*.exr -o clip.avi
```

# SEE ALSO

*gv-remesh*(1), *gv-info*(1), *gv-diff*(1), *gv-play*(1), *ffprobe*(1), *oiiotool*(1)
