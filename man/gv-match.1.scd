gv-match(1)

# NAME

gv-match - match two geometry images on the sphere, source resampled at the target's pixels

# SYNOPSIS

*gv-match* [_options_] _SOURCE.exr_ _TARGET.exr_ *-o* _MATCHED.exr_

# DESCRIPTION

*gv-match* puts two surfaces, each a geometry image on the octahedral layout, into a dense, bijective
correspondence by the spherical matching of Starck, Miller & Hilton, "Video-Based Character Animation",
Sec. 4, and writes _SOURCE_'s surface resampled at _TARGET_'s pixels: pixel j of _MATCHED_ is the point of
_SOURCE_ matched to pixel j of _TARGET_, so that the two images can be blended pixel by pixel (cycles,
transitions) and a clip made consistent.

Each image is a mesh on the sphere: one vertex per pixel (the border pixels the octahedral fold
identifies are one vertex), at the canonical direction of the octahedron 1-to-4 subdivided with new
vertices at the normalised edge midpoints, whose levels are nested. The source's vertices s\_i are moved
on the sphere to minimise E = (1-λ)(E\_disparity(W) + E\_deform(S, W)) + λ E\_density(S) / T² by turns over the fuzzy correspondence W (each row w\_ij ∝ exp(-E\_ij), with
E\_ij = |x\_i-x\_j|²/σx² + |n\_i-n\_j|²/σn² + |c\_i-c\_j|²/σc² + |s\_i-s\_j|²/T², computed about the row's least energy and cut at 3T)
and over the vertices (s\_i moved to the normalised (1-λ)Σ\_j w\_ij s\_j + λ r\_i, r\_i Eq. 3's
density-weighted ring mean), coarse to fine over the levels, T each level's mean edge length, until no
vertex moves further than ε. Positions are compared about each surface's area-weighted centroid.

Beyond the paper: a global rotation is found first, the free energy of the rotation evaluated for
rotations spread evenly over SO(3) at a coarse level and the best refined by Kabsch steps (proper
rotations only: a mirror match is impossible); a rest term (each vertex's Laplacian coordinate in the
level's starting mesh: the rotated canonical mesh at the first level, the coarser level's result
subdivided after it) makes an exact match a fixed point of the regulariser and lets each level keep
what the coarser ones found; each move is clamped to the kernel of the vertex's ring with a floor on
every triangle's area (5 % of its canonical orientation determinant), so that no triangle is ever
inverted; and vertices move in four colour classes (row and column parity) that share no triangle, each
class in parallel, so that the result is the same for any thread count. Targets are taken two levels
finer than the moving vertices, so that a coarse vertex is not pulled onto the nearest of its own
level's samples. Past the 17×17 level, the smooth part of the displacement between the matched points
(the soft-assigned target position minus the source's, averaged over rings) is carried with the
source's positions, and σx shrinks with T (to a tenth at the finest level): a limb that moved between
two frames is compared where it now is, and the finer levels fit what is left.

_MATCHED_ holds the source's positions, normals and colours and every further channel of _SOURCE_
(material coordinates M.X M.Y M.Z among them) at the target's pixels, and the correspondence itself:
S.X S.Y S.Z, the point of the source's canonical sphere each pixel came from. Its header holds
gv:match:rotation (the rotation found, row by row), gv:match:yaw (degrees), gv:match:energy,
gv:match:iterations (per level), gv:match:flips (inverted triangles: 0), and gv:match:source and
gv:match:target, fingerprints of the two inputs that *--init* checks. Images of 255×255 (the paper's
size) are matched on the 257×257 grid and resampled back. Seams hold exactly.

# OPTIONS

*-o, --output* _FILE_
	The matched source, OpenEXR, at the target's size.

*--lambda* _λ_
	Weight of the regulariser against the data (Eq. 4). Default 0.75.

*--sigma-x* _σ_
	Expected position disparity of a correct match, in the images' units. Default 0.05 (5 cm).

*--sigma-n* _σ_
	Expected normal disparity. Default 0.5 (the chord of 30°).

*--sigma-c* _σ_
	Expected colour disparity on 0..255. Default 50.

*--epsilon* _ε_
	A level ends when no vertex moved further than ε on the unit sphere. Default 0.0001.

*--max-iterations* _K_
	Iterations per level at most: the few vertices that oscillate about their optimum would hold a level
	for 100 or more. Default 30 (60 measured 0.1 mm better on consecutive walk frames, for twice the time).

*--levels* _K_
	Match on the finest K levels only (0, the default: all, from the octahedron; 1 with *--init*).

*--yaw-search* _K_
	Try the source turned about the vertical (z) by 360°·k/K for k < K, each with its own rotation
	search, and keep the turn of lowest free energy: a subject who turned round is found, not matched
	front to back. Default 1.

*--init* _MATCHED.exr_
	Start from an earlier match onto the same _TARGET_ (its S channels, inverted) instead of the
	rotation search and the coarse levels: a chain along a clip starts each frame from the last.

*--keep-centroids*
	Compare world positions as they are instead of about each surface's centroid.

*-q, --quiet*, *-v, --verbose*, *--threads* _N_, *--stats* _FILE_, *-h, --help*, *--version*
	As for every gv tool. *--stats* writes the timings, the rotation's free energy, the energy, and per
	level the vertices, iterations, last largest move and flips. The output does not depend on
	*--threads*.

# EXIT STATUS

*0*
	Success.

*1*
	Bad input: a missing or unreadable image, a size neither 2^k+1 nor 255, seams that do not hold,
	values that are not finite, an inside-out surface, an *--init* that is not a match onto this
	target. One line "gv-match: FILE: reason" on stderr and nothing written.

*2*
	Bad usage: an unknown option, a value out of range, no output named.

# EXAMPLES

	gv-match walk/0001.exr walk/0000.exr -o 0001-on-0000.exr

	gv-match walk/0002.exr walk/0000.exr --init 0001-on-0000.exr -o 0002-on-0000.exr

	gv-match --yaw-search 4 turned.exr front.exr -o matched.exr

# SEE ALSO

*gv-remesh*(1), *gv-video*(1), *gv-info*(1), *gv-diff*(1)
