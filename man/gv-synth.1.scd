gv-synth(1)

# NAME

gv-synth - film a synthetic actor in a virtual blue-screen studio, with ground truth

# SYNOPSIS

*gv-synth* -o _DIR_ [*--cameras* _N_] [*--size* _W_x_H_] [*--frames* _N_] [*--motions* _LIST_] [*--seed* _N_] [*--performance* exact|varied] [*--distortion* _K1_] [*--force*] [_options_]

# DESCRIPTION

*gv-synth* is the studio for those who have none. It builds a synthetic actor from a seed (a closed,
genus-0 body with head, arms, hands, legs and feet, patterned shirt, trousers, shoes and hair, and a loose
shirt hem that swings on a spring), makes it perform motions at 25 frames a second, and films it with a
calibrated rig laid out like the paper's studio: cameras in a ring around a 3 m × 2 m × 2 m volume plus a
fifth of them higher up looking down, in front of a blue backdrop and floor with uneven lighting, soft
shadows and sensor noise. The renderer is a CPU rasteriser with a depth buffer and supersampled
antialiasing; the same input gives the same bytes whatever *--threads*.

It writes a capture tree exactly like a real studio's, and beside it the truth real captures never have:

```
DIR/cameras.yaml                              the rig (OpenCV model, z up, floor z = 0, metres)
DIR/<motion>/<camera>/<frame>.png             camera images (frame as 4 digits)
DIR/truth/<motion>/<frame>.ply                the true surface with normals, colours and each vertex's
                                              material coordinate (mx my mz: its rest-pose position)
DIR/truth/<motion>/mask/<camera>/<frame>.png  true masks, 255 = actor
DIR/truth/<motion>/motion.json                root and heading per frame, heels, heel-strike frames
                                              per foot, cycle length and displacement
DIR/truth/synth.json                          the settings and the actor's proportions
```

The motions are *idle*, *walk* and *jog* (cyclic), *kick*, and the transitions *idle-walk*,
*walk-idle*, *walk-jog* and *jog-walk*. The root travels along +x; the actor faces +x.

By default the actor performs them exactly: a cyclic clip is one exact cycle (the frame after the last
is the first again with the root moved on by cycle_displacement), and a transition starts on its
cycle's phase and pose, so clips join with no blending. With *--performance varied* the actor performs
as a real one does, so that clips join only once matched and blended: a cyclic clip holds three
cycles, starting anywhere in the cycle; the pace swells smoothly over two cycles, so that successive
cycles, measured between the strikes of a heel, differ by a frame or two; the stride and the swings of
the trunk, arms and knees swell by a few percent out of step with the cycle, so that no pose repeats;
a transition or the kick starts 3 to 8 frames into the motion it leaves and holds a slightly different
posture; and the gait is planted: a foot lands heel first, stays put on the floor (within 4 cm, as it
leaves from its toes) and swings through the air, so that at each heel strike the heel is on the
floor (the exact gait lands on the ball of the foot and slides it along the floor). The truth is the
take's: the heel strikes are the frames each heel lands, root and heels are per frame,
and cycle and cycle_displacement are the motion's mean ones. Three cycles of walk or jog travel
further than the capture volume is long (about 4.2 m and 5.3 m), so their first and last frames leave
the views of the cameras at either end.

The tree is written beside _DIR_ and renamed onto it when complete. An existing _DIR_ is replaced only
when it is empty or holds the same capture (the same *truth/synth.json*), or with *--force*.

# OPTIONS

*-o, --output* _DIR_
	The capture folder to write.

*--cameras* _N_
	Number of cameras (1 to 100; default 10). Names are cam00, cam01, ...

*--size* _W_x_H_
	Image size (default 720x576, PAL).

*--frames* _N_
	Frames per motion; 0 (the default) films each motion's natural length: one cycle (three with
	*--performance varied*), or the whole kick or transition.

*--motions* _LIST_
	Comma-separated motions to film (default: all eight).

*--seed* _N_
	Chooses the actor's proportions, clothes and colours and the motions' timing (default 1).

*--performance* exact|varied
	How the actor performs the motions (default exact, above). The choice is recorded in
	*truth/synth.json* when it is varied.

*--distortion* _K1_
	Radial distortion coefficient k1 of every camera (default 0).

*--grid-step* _METRES_
	Sample spacing of the marching tetrahedra that cut the actor's skin (default 0.015).

*--supersampling* _N_
	Samples per pixel along each axis (default 3, so 9 samples a pixel: an odd count, so no pixel is exactly half covered). A mask pixel is 255 when at
	least half of its samples hit the actor.

*--force*
	Replace _DIR_ even if it holds a different capture.

*-q, --quiet*, *-v, --verbose*, *--threads* _N_, *--stats* _FILE_, *-h, --help*, *--version*
	As for every gv tool: *--threads* bounds the cameras rendered at once; *--stats* writes timings
	(seconds_per_frame) as JSON.

# EXIT STATUS

*0*
	The capture was written.

*1*
	It could not be written (an output folder holding another capture, a file in the way, a full disk).

*2*
	Bad usage: an unknown motion, zero cameras, a size that is not _W_x_H_, a value out of range.

# EXAMPLES

The default capture, all motions, 10 cameras at 720×576:

	gv-synth -o capture

A tiny capture for a test:

	gv-synth -o tiny --cameras 3 --size 96x72 --frames 3 --motions walk

The motions as an actor would give them, whose clips must be matched and blended to join:

	gv-synth -o varied --performance varied

Key it and compare with the truth:

	gv-key capture --motion walk --frame 0

# SEE ALSO

*gv-key*(1), *gv-hull*(1), *gv-diff*(1)
