gv-key(1)

# NAME

gv-key - chroma-key the person out of blue- or green-screen images

# SYNOPSIS

*gv-key* _CAPTURE_ *--motion* _M_ *--frame* _F_ [_options_]

*gv-key* _IMAGE_ *-o* _MASK_ [_options_]

# DESCRIPTION

*gv-key* writes the mask of the person (8-bit PNG, 255 = person) that *gv-hull* carves with. Given a
capture folder it keys one frame of one motion in every camera and writes
_CAPTURE_/_M_/mask/<camera>/_F_.png; given an image (PNG, JPEG, TIFF, DPX or OpenEXR, read as a
capture's frames are) it writes one mask.

The backdrop is estimated from the image's border (or taken from a clean plate): the chromaticity of its
bright pixels (mean and covariance, outliers such as LED points trimmed) must be blue or green, and if a
good share of the border is dark (a dark wall, as in the Tsinghua dome) dark pixels count as backdrop
too. A pixel is backdrop when its chromaticity is close to the screen's and its brightness is at least
*--shadow* times the screen's, so shadows on the floor stay backdrop. Then an opening removes specks, a
closing fills cracks, the largest connected component is the person and small holes are filled, except
a hole that shows the screen itself (most of its pixels of the screen's chroma and brightness): that is a
narrow gap between the legs or between an arm and the body, and a gap filled here is volume no camera can
carve away.

That key then seeds GrabCut (Rother, Kolmogorov and Blake) as a trimap: the keyed person deeper than
*--core* pixels is sure person, what lies beyond a band of *--band* times the person's height is sure
backdrop, and in the band a colour model of each side and a smoothness term decide. This recovers what
the key cannot tell from the backdrop by brightness or chroma alone, such as dark hair against a dark
wall or clothes shaded towards the floor's colour, and drops thin wall structures the key attached to
the person. Dark pixels within *--dark-reach* of the band's width (by default the whole band) start as
probable person, so that the person's colour model holds its dark parts, such as hair that the key gave
to a dark wall; the colour models compare colours under a tone curve (*--gamma*) that lifts the shadows. Large windows are cut at a reduced scale (*--pixels*). The image
border, where the backdrop was read, stays backdrop unless the key saw the person there.

GrabCut's smoothness term can carry the person across a patch of backdrop that the person encloses, such
as wall between an arm and the body, when the colour models hardly tell the patch apart. So each
connected region that GrabCut adds to the key is kept only if, on average over its pixels, the person's
colour model explains it better than the backdrop's by at least *--support* nats (the log of the ratio
of the two models' densities; the default 0.5 asks for a ratio of about 1.6). Dark hair passes; wall
that the smoothness pulled in does not.

Last, along the outline each pixel's coverage is estimated from the colours of the nearest sure person
and sure backdrop (a 5×5 window, one pixel in from the key's edge on either side, so that colours from
across a narrow gap or from the next stripe of a shirt stay out): a pixel is person when at least half of
it is. *--grow* dilates the result, for reference silhouettes
that are drawn a little outside the person's edge.

An image whose border is not a backdrop at all is refused with a message that says what colour the
border is, rather than written as an empty or full mask.

# OPTIONS

*-o, --output* _MASK_
	The mask to write, when _INPUT_ is one image.

*--motion* _M_, *--frame* _F_
	The motion and frame to key, when _INPUT_ is a capture folder.

*--plate* _P_
	A clean plate (the empty studio): an image file, or for a capture the motion whose frame 0 shows
	the empty studio in every camera.

*--screen* blue|green|auto
	The screen's colour; auto (the default) takes whichever the border shows.

*--border* _FRACTION_
	Width of the border band that shows the backdrop, as a fraction of the smaller image side
	(default 0.03).

*--threshold* _SIGMAS_
	Chroma distance from the screen, in its standard deviations, beyond which a pixel is person
	(default 6).

*--shadow* _FRACTION_
	The darkest fraction of the screen's brightness still taken for screen (default 0.3).

*--dark* _LEVEL_
	Brightness from 0 to 1 below which a pixel belongs to a dark wall when the border shows one
	(default 0.09).

*--open* _PIXELS_, *--close* _PIXELS_
	Radii of the morphological opening and closing (defaults 1 and 0: a closing would also fill the gaps under the arms).

*--holes* _FRACTION_
	Holes in the person smaller than this fraction of the image are filled (default 0.002), unless they
	show the screen.

*--grabcut* _ROUNDS_
	GrabCut rounds in the band around the keyed person; 0 keeps the key as it is (default 4). With a
	clean plate the key is used as it is, and so it is for a person too small for GrabCut: one whose
	limbs (taken as 3% of its height) are no wider than the opening by *--core*, which would cut them
	from its sure part (with the default core, a person under about 235 pixels tall), or whose band is
	under 4 pixels.

*--band* _FRACTION_
	Width of the band GrabCut decides, as a fraction of the keyed person's height (default 0.08).

*--dark-reach* _FRACTION_
	Dark pixels closer to the person than this fraction of the band start as probable person
	(default 1, the whole band); further out they start as probable backdrop.

*--support* _NATS_
	The mean log-likelihood ratio, person's colour model to backdrop's, that a region GrabCut adds to
	the key must reach to stay (default 0.5). Higher values drop more of what GrabCut adds; a large
	negative value keeps all of it.

*--core* _PIXELS_
	Depth inside the keyed person beyond which it is sure person, and the radius of the opening that
	keeps thin attached structures out of that seed (default 3).

*--gamma* _EXPONENT_
	The tone curve under which GrabCut compares colours; below 1 it lifts the shadows (default 0.6).

*--pixels* _N_
	GrabCut windows larger than this many pixels are cut at a reduced scale and the outline is
	interpolated back (default 150000); larger values are slower and a little sharper, and lose thin
	dark hair against a dark wall less often.

*--grow* _PIXELS_
	Dilate the final mask by this radius (default 0).

*--no-refine*
	Skip the coverage estimate along the outline.

*-q, --quiet*, *-v, --verbose*, *--threads* _N_, *--stats* _FILE_, *-h, --help*, *--version*
	As for every gv tool; *--threads* bounds the cameras keyed at once.

# EXIT STATUS

*0*
	The masks were written.

*1*
	Bad input: a missing or unreadable image, a border that is not a backdrop, an image where
	nothing (or everything) stands out from the backdrop. With a capture each bad camera is
	reported, then the run fails.

*2*
	Bad usage: a capture without *--motion* and *--frame*, an image without *-o*, a value out of range.

# EXAMPLES

Key frame 12 of the walk in every camera:

	gv-key capture --motion walk --frame 12

One image, against a green floor and a dark wall:

	gv-key WD2_0_00020.png -o mask.png

An object on black cloth (the Middlebury temple, imported by *gv-import*): the pixels brighter than
0.12 are object, the largest region of them kept and its small holes filled, with no GrabCut, whose
band would take in the lit folds of the cloth:

	gv-key temple --motion static --frame 0 --dark 0.12 --grabcut 0

# SEE ALSO

*gv-synth*(1), *gv-hull*(1)
