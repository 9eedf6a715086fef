# blender -b --factory-startup --python-exit-code 1 --python tests/export/blender-import.py -- FILE.glb
#
# Imports a gv-export file with Blender's own glTF importer and checks it against what the file says:
# the frame count of every clip, every frame's vertex count, the first clip's animation showing one frame
# at a time in order, the first frame's bounding box in gv's coordinates (z up, metres), and, imported a
# second time with "merge vertices", that the first frame welds into a closed genus-0 mesh (every edge
# between two faces, V − E + F = 2) of as many vertices as the file has distinct positions with their
# normals. One line per check on stdout; an exception (exit status 1) on a mismatch.
import json
import struct
import sys

import numpy

numpy.bool = bool  # Debian's Blender 3.4 importer still uses np.bool, which numpy 1.24 removed

import bmesh
import bpy
from mathutils import Vector

path = sys.argv[sys.argv.index("--") + 1]
with open(path, "rb") as f:
    data = f.read()
json_length = struct.unpack_from("<I", data, 12)[0]
gltf = json.loads(data[20:20 + json_length])
binary = data[20 + json_length + 8:]

nodes, meshes, accessors, views = gltf["nodes"], gltf["meshes"], gltf["accessors"], gltf["bufferViews"]


def attribute(node, name, form):
    """A frame node's attribute (POSITION: 3 uint16, NORMAL: 3 int8): its accessor and its values."""
    accessor = accessors[meshes[nodes[node]["mesh"]]["primitives"][0]["attributes"][name]]
    view = views[accessor["bufferView"]]
    start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    return accessor, [struct.unpack_from(form, binary, start + i * view["byteStride"]) for i in range(accessor["count"])]


def check(what, got, expected):
    print(f"{what}: {got} (file: {expected})")
    if got != expected:
        raise RuntimeError(f"{what}: Blender has {got}, the file says {expected}")


def import_file(merge):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = 1000  # keys at whole milliseconds: frame = 1 + 1000·t
    bpy.ops.import_scene.gltf(filepath=path, merge_vertices=merge)
    bpy.context.scene.frame_set(1)


import_file(merge=False)
clip_nodes = nodes[0]["children"]
for c in clip_nodes:
    clip = nodes[c]
    frame_objects = [bpy.data.objects[nodes[f]["name"]] for f in clip["children"]]
    check(f"{clip['name']}: frames", len(frame_objects), len(clip["children"]))
    counts = {len(o.data.vertices) for o in frame_objects}
    check(f"{clip['name']}: vertices per frame", counts, {accessors[meshes[nodes[f]["mesh"]]["primitives"][0]["attributes"]["POSITION"]]["count"] for f in clip["children"]})

# The first clip's animation, which Blender makes the active one: in the middle of each frame's time
# exactly that frame's object is shown (scale 1), every other one hidden (scale 0).
first = clip_nodes[0]
frames = nodes[first]["children"]
animation = gltf["animations"][0]
duration = max(accessors[s["input"]]["max"][0] for s in animation["samplers"])
shown = []
for i in range(len(frames)):
    bpy.context.scene.frame_set(1 + round(1000 * (i + 0.5) * duration / len(frames)))
    shown.append([k for k, f in enumerate(frames) if bpy.data.objects[nodes[f]["name"]].scale.length > 0.5])
check(f"{nodes[first]['name']}: frame shown at each frame's time", shown, [[i] for i in range(len(frames))])
bpy.context.scene.frame_set(1)

frame0 = nodes[first]["children"][0]
obj = bpy.data.objects[nodes[frame0]["name"]]
world = [obj.matrix_world @ v.co for v in obj.data.vertices]
lo = [min(p[a] for p in world) for a in range(3)]
hi = [max(p[a] for p in world) for a in range(3)]
accessor, points = attribute(frame0, "POSITION", "<3H")
origin, step = nodes[first]["translation"], nodes[first]["scale"]
file_lo = [origin[a] + accessor["min"][a] * step[a] for a in range(3)]
file_hi = [origin[a] + accessor["max"][a] * step[a] for a in range(3)]
# Blender keeps single-precision coordinates: agreement to a micrometre is what it can show.
error = max(abs(x - y) for x, y in zip(lo + hi, file_lo + file_hi))
print(f"first frame's box: {[round(x, 6) for x in lo]} .. {[round(x, 6) for x in hi]} m, {error * 1e6:.3f} µm from the file's")
if error > 1e-6:
    raise RuntimeError(f"first frame's box is {error} m from the file's")

import_file(merge=True)
obj = bpy.data.objects[nodes[frame0]["name"]]
bm = bmesh.new()
bm.from_mesh(obj.data)
v, e, f = len(bm.verts), len(bm.edges), len(bm.faces)
# Blender merges the vertices of one position and one normal: the seam's twins, which share both, and
# nothing else but points of a surface that touches itself, which share a 16-bit position only.
check("first frame welded: vertices", v, len(set(zip(points, attribute(frame0, "NORMAL", "<3b")[1]))))
check("first frame welded: every edge between two faces", all(edge.is_manifold for edge in bm.edges), True)
check("first frame welded: V - E + F", v - e + f, 2)
print("ok")
