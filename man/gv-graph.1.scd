gv-graph(1)

# NAME

gv-graph - build the motion graph of a character from its geometry videos alone

# SYNOPSIS

*gv-graph* _CLIP.avi_|_DIR_... *-o* _graph.json_ [*--rig* _cameras.yaml_] [*--one-shot* _NAME_,...] [*--max-distance* _D_] [*--min-cycle* _S_] [*--window* _K_] [_options_]

# DESCRIPTION

*gv-graph* finds, in a character's geometry videos (see *gv-video*(1)) and nothing else, what the
motion graph of Starck, Miller & Hilton's video-based characters needs, and writes it as the JSON that
*gv-play*(1) plays. A folder stands for the *\*.avi* files in it, in name order; each clip is named after
its file. A clip named _A-B_, where _A_ and _B_ are clips too, is a transition from _A_ to _B_; a clip
named with *--one-shot* (a kick) is a move that leaves and returns to the cyclic clip most like its
ends; every other clip is a cyclic state and must hold one whole cycle.

All clips must have one size and one frame rate. The floor and the up axis are the rig's (*--rig*, the
_up_ and _floor_ of *cameras.yaml*), else z up and the floor at z = 0. Per clip:

*Root motion*: per frame, the centre of the trunk (the surface between 40 % and 70 % of the standing
height, within the hips' half-width of its centre, so that the arms and a kicked leg move it little) on
the floor, and the heading: at 0.5 m/s and faster, the direction the root travels over the clip's
cycle (or the cycle of the clip a transition leaves); standing (below 0.1 m/s), the normal of the
trunk's wide side, turned the way the feet point and averaged over the cycle (or the cycles of the
clips a transition joins) so that the twist of each step averages out; in between, a mix of the two.

*Heel strikes*: per frame the lowest point of each foot (the surface below 12 % of the standing
height, left or right of the heading); a strike where it comes down to within 1 cm (for 1.75 m) of
the lowest that foot gets in the clip, having been above it the frame before.

*Cycle*: the frames _start_ to _end_ whose loop is nearest seamless: frame _end_+1 like frame
_start_ over a window of frames, or, for a clip that is exactly one cycle, the last frame followed by
the first like the clip's own frame-to-frame steps.

*Transitions*: where a clip is left (the frame after which the transition's first frame plays) and
entered (the frame that plays after the transition's last), chosen among the frames that put both
clips' strikes of the same foot in step, or among all frames when one has no strikes (idle, a kick).

Frames are compared by a shape-and-motion distance that needs no correspondence between their surfaces
(Huang, Hilton & Starck 2009): the surface in a cylindrical histogram about the root (10 cm radial
bins, 30° from the heading, 10 cm high), area-weighted; half the L1 difference of two histograms (the
fraction of the surface that lies elsewhere) plus 0.1 per m/s of difference between the roots'
velocities, averaged over *--window* frames either side.

The graph's root poses are in the rig's coordinates, headings about its up axis. What was measured
rides in each clip's _measured_ object: the strike frames, the cycle and its loop's distance, the
clip's median frame-to-frame distance, and each transition's leave and enter distances. The file is
written beside itself and renamed into place; same inputs, same bytes, whatever *--threads*.

# OPTIONS

*-o, --output* _graph.json_
	The motion graph to write. Video paths in it are relative to its folder.

*--rig* _cameras.yaml_
	The rig whose up axis and floor the clips stand on.

*--one-shot* _NAME_,...
	Clips that are one-shot moves, not cycles.

*--max-distance* _D_
	The farthest distance a cycle's loop may have, and how much farther than the joined clip's
	median frame-to-frame distance (which holds a reconstruction's noise) a transition's join may be
	(default 0.25); beyond it *gv-graph* fails, naming the clips and how far apart they are.

*--min-cycle* _S_
	The shortest cycle, in seconds (default 0.4); a cyclic clip must have at least that many frames.

*--window* _K_
	Frames either side compared at a join or a loop (default 2).

*-q, --quiet*
	No warnings.

*-v, --verbose*
	A note with the number of clips and transitions.

*--threads* _N_
	Threads for the histograms (0: one per core). The output does not depend on it.

*--stats* _FILE_
	Write the number of clips and transitions as JSON.

*-h, --help*, *--version*
	Show the usage or the version.

# EXIT STATUS

*0*
	Success.

*1*
	Bad input: a missing or damaged video, clips of different sizes or frame rates, a cyclic clip too
	short for a cycle or with no loop within *--max-distance*, a transition with nothing in the clip
	it leaves or enters alike enough to join (the line names both clips, the nearest frame and how far
	apart it is). One line _gv-graph: FILE: reason_ on stderr, and no graph written.

*2*
	Bad usage: an unknown or malformed option, no input, no *-o*, a *--one-shot* naming no clip.

# EXAMPLES

The graph of a character built by *scripts/character.mk*, which *gv-blend*(1) then blends into the graph
the player plays:

	gv-graph out/character/\*.avi --one-shot kick --rig capture/cameras.yaml -o out/character/clips.json

# SEE ALSO

*gv-blend*(1), *gv-play*(1), *gv-video*(1), *gv-info*(1), *gv-synth*(1)
