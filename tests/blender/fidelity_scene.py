"""Runs inside Blender: the add-on test's scene (scratch_scene.py: a keyed box, an armature-driven box
and a box following a keyed empty through a constraint, over a UV-mapped plate, frames 1-12) exported as
glTF, and the thesis' contacts found by brute force in Blender's own evaluation of the same frames.

The follower's constraint is baked to keys first (the importer evaluates no constraints). For every frame,
every vertex of every box (Blender's evaluated mesh, so the armature's deformation is Blender's) is
compared with each plate triangle (mathutils' closest point on a triangle); within the threshold, the
closest point's UV (barycentric in its triangle) is one contact. Written as JSON: the contacts' UVs and
distances, the threshold, the frames."""
import json
import os
import sys

import bpy
from mathutils import Vector
from mathutils.geometry import barycentric_transform, closest_point_on_tri

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scratch_scene  # noqa: E402

out = sys.argv[sys.argv.index("--") + 1]
plate, parts, _ = scratch_scene.build()
scene = bpy.context.scene
first, last = scratch_scene.FRAMES

follower = bpy.data.objects["follower"]
bpy.ops.object.select_all(action="DESELECT")
follower.select_set(True)
bpy.context.view_layer.objects.active = follower
bpy.ops.nla.bake(frame_start=first, frame_end=last, only_selected=True, visual_keying=True,
                 clear_constraints=True, bake_types={"OBJECT"})
bpy.ops.object.select_all(action="DESELECT")

bpy.ops.export_scene.gltf(filepath=os.path.join(out, "scene.glb"), export_format="GLB",
                          export_animations=True, export_force_sampling=True, export_apply=False)

mesh = plate.data
mesh.calc_loop_triangles()
uv = mesh.uv_layers.active.data
tris = []
for lt in mesh.loop_triangles:
    corners = [plate.matrix_world @ mesh.vertices[v].co for v in lt.vertices]
    uvs = [Vector((uv[k].uv[0], uv[k].uv[1], 0.0)) for k in lt.loops]
    tris.append((corners, uvs))

contacts = []
for frame in range(first, last + 1):
    scene.frame_set(frame)
    dg = bpy.context.evaluated_depsgraph_get()
    for part in parts:
        ev = part.evaluated_get(dg)
        m = ev.to_mesh()
        points = {tuple(ev.matrix_world @ v.co) for v in m.vertices}  # welded by position
        ev.to_mesh_clear()
        for p in sorted(points):
            p = Vector(p)
            best = None
            for corners, uvs in tris:
                q = closest_point_on_tri(p, *corners)
                d = (p - q).length
                if best is None or d < best[0]:
                    best = (d, barycentric_transform(q, *corners, *uvs))
            if best[0] <= scratch_scene.THRESHOLD:
                contacts.append({"frame": frame, "part": part.name, "distance": best[0],
                                 "u": best[1][0], "v": best[1][1]})

with open(os.path.join(out, "reference.json"), "w") as f:
    json.dump({"threshold": scratch_scene.THRESHOLD, "frames": [first, last], "contacts": contacts}, f)
