gv-import(1)

# NAME

gv-import - convert a public multi-view data set into a gv capture tree

# SYNOPSIS

*gv-import* [*--motion* _NAME_] [*--force*] [_options_] _DATASET_ *-o* _CAPTURE_

# DESCRIPTION

*gv-import* reads the calibration of a data set folder, converts it into _CAPTURE_/cameras.yaml
(OpenCV FileStorage YAML: per camera *name*, *width*, *height*, *K*, *dist*, *R*, *t*, and the rig's
*up*, *floor* and *units*), and lays out its images and silhouettes as a capture tree:

	_CAPTURE_/cameras.yaml++
_CAPTURE_/_MOTION_/_CAMERA_/0000.png, 0001.png, ...++
_CAPTURE_/_MOTION_/mask/_CAMERA_/0000.png, ...

Images are symbolic links to the data set's own PNGs (absolute paths: the data set must stay where it
is), so an import costs almost nothing. Frames are numbered from 0000 in the order of the data set's
frame numbers.

The layout is recognised from the files of _DATASET_:

*Middlebury* multi-view stereo (*\*\_par.txt*: K, R, t per image)
	Cameras are named after their images (*dinoSR0001*); one frame; no masks. Metres; the data set
	states no up direction, so *up* is left at +z. Motion *static*.

*Tsinghua* capture dome (*calibParams\*.txt*: K with its skew term, radial k1 k2, [R|t])
	Cameras *cam00*, *cam01*, ...; the colour images from _images/_ and the RGB silhouettes of
	_silhouettes/_ written as 8-bit grey masks. The world is camera 0's frame, whose units are not
	stated: *units* is *dm*, *up* is the normal of the ring of cameras (some 24° from camera 0's -y),
	and the floor is the lowest point of the visual hull of the first frame's silhouettes, or, without
	silhouettes, at the feet that the data set's README gives (the cameras.yaml says which in a
	comment). Motion *static*.

*MIT* articulated mesh animation (*calibration/Camera\*.Pmat.cal*: one 3×4 projection matrix each)
	Each matrix is decomposed by RQ into K (positive diagonal, K(2,2) = 1), R (a rotation) and t.
	Cameras *cam1* ... *cam8*; the soft-edged silhouettes are linked as masks (readers threshold them
	at 128); no colour images. Metres, y up, floor y = 0. Motion *crane*.

A calibration states no image size: each camera's *width* and *height* are those of its first image,
else of its first mask. Every calibration value is checked (finite K with positive focal lengths, R a rotation to 1e-6,
positive image sizes, unique names). The tree is built in a hidden folder beside _CAPTURE_ and renamed
into place at the end: a failure leaves nothing behind.

# OPTIONS

*-o, --output* _CAPTURE_
	The capture folder to write. It must not exist or be empty, unless *--force* is given.

*--motion* _NAME_
	The motion folder's name (default: *static*, or *crane* for the MIT set).

*--force*
	Replace a capture folder that is not empty.

*-q, --quiet*, *-v, --verbose*
	No warnings; notes on stderr (the number of cameras and frames imported).

*--threads* _N_
	Accepted for uniformity; the import is a single thread.

*--stats* _FILE_
	Write the timings as JSON to _FILE_.

*-h, --help*, *--version*
	Print the options or the version and exit.

# EXIT STATUS

*0*
	The capture tree was written.

*1*
	Bad input: a missing or unrecognised folder, a malformed or absurd calibration, missing frames, or
	a capture folder that exists and is not empty. One line *gv-import: FILE: reason* on stderr.

*2*
	Bad usage: a missing or unknown option, or a motion name that is not a plain folder name.

# EXAMPLES

Import the Tsinghua dome set and look at its rig:

	gv-import ../shared/data/tsinghua_dome_wd2 -o wd2++
gv-info wd2/cameras.yaml

Import the MIT silhouettes under another motion name, replacing an earlier import:

	gv-import --motion crane2 --force ../shared/data/mit_vlasic2008_crane_silhouettes -o crane

# SEE ALSO

*gv-synth*(1), *gv-key*(1), *gv-hull*(1), *gv-info*(1)
