gv-play(1)

# NAME

gv-play - play a motion graph or a geometry video in real time, from any viewpoint

# SYNOPSIS

*gv-play* [_options_] _GRAPH.json_|_CLIP.avi_

# DESCRIPTION

*gv-play* loads a character's motion graph with every geometry video in texture memory (or a single
geometry video, played as free-viewpoint video) and shows it in an OpenGL 3.3 window. Each vertex's
position is fetched from a 16-bit texture array in the vertex shader and dequantised with the clip's
origin and step; its normal, computed once at load from the full-size image, travels in 16 bits in the
same texel, so a vertex costs one lookup. Back faces are culled (each clip's orientation is judged at
load, so an inside-out clip shows its near side too) and the character is drawn before the floor. A
floor with a grid and a contact shadow shows the character's direction and speed. The level of detail
(257², 129², 65², every second texel of the level before) follows the character's size on screen unless
*--lod* fixes it: 65² up to 256 pixels tall, 129² up to 512, 257² above (a grid row per 4 pixels or
finer). For a software renderer, which shades vertices and sets up triangles on one thread, the
triangles are indexed tile by tile so that its vertex cache shades each vertex about once, and the
character is lit per vertex, at these sizes a triangle covering a pixel or a few.

The player's world is z up with the floor at z = 0. With a rig (*--rig* or *--camera*), its *up* and
*floor* (see *cameras.yaml*) bring a character reconstructed in the rig's frame into that world, so a
y-up data set walks on its own floor; capture cameras still see exactly what they saw.

A graph starts in its first cyclic clip. A key asks for a state; the player goes there through the
graph's transitions, leaving a clip only at a frame the transition lists, so the motion never jumps.
Root motion moves the character over the floor.

Every file is read and checked before a window opens: a graph whose transition names a missing clip,
videos of different sizes, a frame count that differs from the graph's, a damaged video are each one line
on stderr and exit status 1.

# KEYS AND MOUSE

*1* *2* *3* *k*: idle, walk, jog, kick when the graph has them; otherwise digit _i_ is the graph's _i_-th
clip. *Left* *Right*: turn the walking direction (in cyclic states). Left drag: orbit; right or middle
drag: pan; wheel: zoom. *f*: follow the character (the orbit turns about its root, at the height of its clip's middle). *c*: the rig's cameras in turn, then the free view.
*Space*: pause; *.* and *,*: step forward and back (a single video); *+* and *-*: speed. *q*, *Esc*: quit.

# OPTIONS

*--script* _SCRIPT_
	Control by frame number, deterministically: entries _FRAME_:_CLIP_ ask for a clip, _FRAME_:turn=_DEGREES_
	turns the walking direction, e.g. "0:idle 50:walk 80:turn=30 120:jog". Frames must not decrease.

*--frames* _N_
	Render _N_ frames headless (one graph frame each), then stop. Without it, a headless run renders up to
	the script's last frame or one cycle of the first clip, whichever is longer.

*--record* _OUT.avi_
	Write what is shown as a lossless video (AVI, FFV1), renamed into place when complete.

*--screenshot* _DIR/%04d.png_|_OUT.png_
	Write each frame as PNG, numbered from 0, or only the last frame when the name has no *%d*.

*--camera* _CAMERAS.yaml:NAME_
	Render exactly through a capture camera: the camera's K, R, t and image size (lens distortion is
	ignored), so a render lines up pixel for pixel with that camera's image.

*--rig* _CAMERAS.yaml_
	The cameras that *c* cycles through (by default the rig of *--camera*), and the rig whose *up* and
	*floor* the player uses.

*--bench* _N_
	Render _N_ frames with vsync off, each shown in the (hidden) window and swapped as on screen, and
	print, on stdout, the frames, seconds, frames per second, CPU
	milliseconds per frame (every thread, the software renderer's too: steadier than the frame rate on
	a loaded machine), load and upload times, the texture memory used and how many frames each level of
	detail drew (*lod_frames* 257:_n_ 129:_n_ 65:_n_).

*--lod* _auto_|_0_|_1_|_2_
	The level of detail: by the character's size on screen, or fixed (0 is the full size).

*--width* _W_, *--height* _H_
	The window's size (default 720×576); *--camera* uses the camera's.

*--distance* _M_
	Start the orbit camera _M_ metres from the character (0.5 to 50; by default 2.2 times its size, at
	least 2); the wheel zooms from there.

*--speed* _S_
	Playback speed of a single video (1/16 to 16).

*--no-status*
	Hide the on-screen status line (state, frame, fps, level of detail).

*--no-floor*
	Draw the character alone.

*--trace* _FILE_|-
	Write one line per frame shown: index, state, its frame, the root's x, y and heading in degrees.

*--dry-run*
	Run the control for *--frames* frames without OpenGL, for *--trace*.

*-q*, *--quiet*, *-v*, *--verbose*, *--threads* _N_, *--stats* _FILE_, *-h*, *--help*, *--version*
	As for every gv tool; *--stats* holds the load, upload and total seconds and the texture bytes.

# EXIT STATUS

*0*
	Success.

*1*
	Bad input (a file that is missing, damaged or inconsistent) or no OpenGL 3.3 context.

*2*
	Bad usage.

# EXAMPLES

Steer the character:

	gv-play character/graph.json --rig capture/cameras.yaml

Record a scripted run headless:

	xvfb-run -a -s "-screen 0 1280x1024x24" gv-play graph.json --script "0:idle 50:walk 120:jog" --frames 200 --record run.avi

Render frame 0 of a clip through camera cam03 of the capture:

	xvfb-run -a gv-play walk.avi --camera capture/cameras.yaml:cam03 --frames 1 --no-status --screenshot cam03.png

# SEE ALSO

*gv-video*(1), *gv-graph*(1), *gv-blend*(1), *gv-info*(1)
