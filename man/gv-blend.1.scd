gv-blend(1)

# NAME

gv-blend - make a motion graph's cycles seamless and blend its transitions from matched geometry images

# SYNOPSIS

*gv-blend* _graph.json_ *-o* _blended.json_ [*--rig* _cameras.yaml_] [*--blend-frames* _N_|auto] [*--method* match|pixel|cut] [*--ease* linear|smooth] [_options_]

# DESCRIPTION

*gv-blend* does §5 of Starck, Miller & Hilton's video-based characters on a motion graph found by
*gv-graph*(1): it writes the geometry videos the graph plays, so that no cycle end and no transition
shows a jump.

*Cycles*: each cyclic clip is cut to the cycle *gv-graph* found (its _measured.cycle_), and its last
_N_ frames are blended with the _N_ frames before its start, a cycle earlier, so that its last frame
flows into its first. A clip that starts on its cycle blends its first frames with the frames after its
end instead; a clip that is exactly one cycle has nothing to blend and is only copied.

*Transitions*: the first _N_ frames of each transition are blended with the frames of the clip it
leaves that would have followed its leave frame, and its last _N_ frames with the frames of the clip it
enters before its enter frame (at most half the transition's frames each).

Each blended frame mixes the frame shown with the frame of the other clip at the same moment, both with
their root motion taken out: the other frame is put into correspondence with it by spherical matching
(*gv-match*(1), with its defaults) and the two are mixed linearly at each pixel, with weights rising
from the clip before the blend to the clip after it, _(j+1)/(N+1)_ at the _j_-th of _N_ frames. The
root motion is mixed with the same weights, the other frame's root placed where the player would put it.

The blended graph is written to _blended.json_, its videos into the folder beside it named after it
(_graph.json_ → _graph/walk.avi_), in the inputs' size, rate and quantisation. Leave and enter frames are
counted in the cut clips. Each video and the graph are written beside themselves and renamed into place;
same inputs, same bytes, whatever *--threads*.

# OPTIONS

*-o, --output* _blended.json_
	The blended motion graph to write.

*--rig* _cameras.yaml_
	The rig whose up axis and floor the clips stand on (default: z up, the floor at z = 0), as given to
	*gv-graph*.

*--blend-frames* _N_|auto
	Frames blended at each join, 1 to 50 (default 5, the paper's). *auto* chooses per join, the
	farther apart the poses the longer (Wang & Bodenheimer 2004): a hard cut whose change is _r_ times
	the clips' own motion around it (the seam figure of *scripts/bench-blend*), blended linearly over
	_n_ frames, leaves steps of about 1 + (_r_ − 1)/(_n_ + 1) times the motion; _n_ is the fewest frames
	that keep that within 1.1, from 2 to 25.

*--method* match|pixel|cut
	*match* (the default) blends matched frames; *pixel* mixes pixel _j_ with pixel _j_, without
	matching; *cut* cuts the cycles and copies the transitions without blending. The last two are the
	controls the seam figure is measured against.

*--ease* linear|smooth
	The weights over a blend: linear (the paper) or smoothstep.

*-q, --quiet*
	No warnings and no progress line.

*-v, --verbose*
	A note with the number of clips and transitions blended.

*--threads* _N_
	Threads for the matching (0: one per core). The output does not depend on it.

*--stats* _FILE_
	Write, per clip and transition, its frames, its cycle and how many frames were blended, as JSON.

*-h, --help*, *--version*
	Show the usage or the version.

# EXIT STATUS

*0*
	Success.

*1*
	Bad input: a missing or damaged graph or video, a video that is not the size, rate or length the
	graph gives, a transition that joins a clip that is not cyclic, a frame that cannot be matched. One
	line _gv-blend: FILE: reason_ on stderr, and no graph written.

*2*
	Bad usage: an unknown or malformed option, no input, no *-o*.

# EXAMPLES

The character built by *scripts/character.mk*: the graph found in its clips, then blended:

	gv-graph out/character/\*.avi --one-shot kick --rig capture/cameras.yaml -o out/character/clips.json
	gv-blend out/character/clips.json --rig capture/cameras.yaml -o out/character/graph.json

# SEE ALSO

*gv-graph*(1), *gv-match*(1), *gv-play*(1), *gv-video*(1)
