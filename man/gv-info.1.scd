gv-info(1)

# NAME

gv-info - describe gv files: rigs, meshes, volumes, geometry images and videos, motion graphs

# SYNOPSIS

*gv-info* [_options_] _FILE_...

# DESCRIPTION

*gv-info* prints what each _FILE_ holds, one *key: value* per line under a *FILE:* heading, or with
*--json* one JSON array with an object per file. The kind of file is found from its first bytes, then
from its extension:

- *rig* (_cameras.yaml_): the cameras with their image size, focal lengths, principal point and whether
  they have lens distortion; the up direction, the floor and the units.
- *mesh* (PLY, OBJ, OFF): vertices, faces, edges, bounds; whether normals, colours and the *sphere* and
  *material* vertex properties are present; manifoldness (edges with more than two faces and vertices
  where separate fans meet are counted on the file's own face list), boundary loops, connected
  components, Euler characteristic, genus and the smallest face area.
- *volume* (OpenVDB): each grid with its type, voxel size, active voxels and world bounds (the outer
  faces of the active voxels), and the provenance.
- *geometry image* (OpenEXR): size, subdivision level, units, channels, bounds, and whether the
  octahedral seam identities hold (to 1e-5), with the largest seam error.
- *geometry video* (AVI): frames, frame rate, size, quantisation bits, origin and step in millimetres,
  and bytes per frame.
- *motion graph* (JSON): frame rate, clips and transitions with their videos and frame counts.

A file that cannot be described gets one line *gv-info: FILE: reason* on standard error; the other
files are still described, and the exit status is 1.

# OPTIONS

*--json*
	Write one JSON array of descriptions instead of text. Each object has the key *file* and then the
	keys of the text form, nested.

*-q*, *--quiet*
	No warnings on standard error.

*-v*, *--verbose*
	Notes on standard error (*-vv* for more).

*--threads* _N_
	Worker threads (0: one per core). *gv-info* works on one thread; accepted for uniformity.

*--stats* _FILE_
	Write timings as JSON to _FILE_.

*-h*, *--help*
	Show the options and exit.

*--version*
	Show the version and exit.

# EXIT STATUS

*0*
	Every file was described.

*1*
	At least one file could not be read or is not a kind *gv-info* knows.

*2*
	Bad usage (an unknown option, no file).

# EXAMPLES

Describe a rig and a mesh:

	gv-info capture/cameras.yaml mesh.ply

Check that a mesh is a closed genus-0 surface in a script:

	gv-info --json mesh.ply | python3 -c 'import json,sys; print(json.load(sys.stdin)[0]["genus"])'

# SEE ALSO

*gv-diff*(1), *gv-sphmap*(1), *gv-video*(1), *oiiotool*(1), *ffprobe*(1)
