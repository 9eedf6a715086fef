gv-export(1)

# NAME

gv-export - write a geometry video, or a motion graph's clips, as binary glTF 2.0

# SYNOPSIS

*gv-export* _CLIP.avi_ *-o* _CLIP.glb_ [*--size* _N_] [_options_]

*gv-export* _GRAPH.json_ *-o* _CHARACTER.glb_ [*--size* _N_] [_options_]

# DESCRIPTION

*gv-export* writes a geometry video (see *gv-video*(1)), or every clip of a motion graph (see
*gv-graph*(1)), as one binary glTF 2.0 file that Blender, game engines and web viewers open: the
character as a node, a node per clip, and under it a mesh per frame, with one animation per clip.

Each frame's mesh is the geometry image's grid triangulated as *gv-play*(1) draws it: every cell of
the octahedral layout split along the diagonal parallel to its quadrant's octahedron edge, each
triangle counter-clockwise seen from outside (a frame whose parameterization reverses orientation has
its triangles written reversed). There is a vertex per pixel, with the pixel's centre as its texture
coordinate; the pixels that the octahedral border makes one point of the sphere take every value from
one of them, so that they are one point bit for bit and a consumer that merges vertices by position
(Blender's importer option *Merge Vertices*) gets the closed mesh. Positions are the video's own
16-bit values (the *KHR_mesh_quantization* extension, which the file requires), turned back into
metres by the clip node's translation and scale (the video's origin and step), so nothing is lost
against the video; normals are the video reader's, in 8 bits; the colour of each frame is a PNG
texture in the octahedral layout holding the video's 8-bit colour as *gv-play* shows it. The root node
turns gv's z-up world into glTF's y-up, so that an importer that converts back (Blender) shows the
character as gv does. The triangles and texture coordinates, alike for every frame, are written once.

Today's clips give every frame a parameterization of its own, so the frames cannot be one mesh with
morph targets: a clip's animation shows one frame node at a time, its scale stepping (*STEP*
interpolation) from 0 to 1 at the frame's time and back to 0 at the next frame's, at the clip's frame
rate (the graph's, for a graph); the last frame holds to the clip's end, so that a loop shows every
frame for one frame's time. It also shows that clip's node and hides the others. Without an animation
playing, the first clip's first frame shows. A graph's transitions are not written.

Every video's header is read, and checked against the graph, before the first frame is decoded. The
file is written to a temporary file beside _OUT.glb_ and renamed when whole. Same input, same bytes.

# OPTIONS

*-o, --output* _OUT.glb_
	The file to write.

*--size* _N_
	Write the level of detail of size _N_ instead of the clips' own: one of the levels *gv-play*
	draws, every 2nd pixel of the level before (257, 129 and 65 for a 257² clip), for the mesh and the
	texture alike. About a quarter of the bytes per halving.

*-q, --quiet*
	No warnings and no progress.

*-v, --verbose*
	A note on stderr: clips, frames and bytes written.

*--threads* _N_
	Threads of the video decoder (0: one per core). The output does not depend on it.

*--stats* _FILE_
	Write the time taken, clips, frames, size, bytes and bytes per frame as JSON.

*-h, --help*, *--version*
	Show the usage or the version.

# EXIT STATUS

*0*
	Success.

*1*
	Bad input: a missing, damaged or truncated video, a file that is no geometry video, a graph whose
	videos are missing or hold another frame count than it says, an output that cannot be written.
	One line _gv-export: FILE: reason_ on stderr, and no output left behind.

*2*
	Bad usage: an unknown option, no input or no *-o*, a *--size* that is not a level of the clips.

# EXAMPLES

A clip, and a whole character at the 129² level:

```
gv-export walk.avi -o walk.glb
gv-export graph.json --size 129 -o character.glb
```

Check a file with the Khronos validator as gv's tests do (*scripts/setup --full* installs it), and open
it in Blender, its frames welded into closed meshes:

```
NODE_PATH=build/node/node_modules tests/export/gltf-validate walk.glb
blender --python-expr 'import bpy; bpy.ops.import_scene.gltf(filepath="walk.glb", merge_vertices=True)'
```

# SEE ALSO

*gv-video*(1), *gv-graph*(1), *gv-play*(1), *gv-info*(1), *blender*(1)
