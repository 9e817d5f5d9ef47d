"""Blender (headless) close-up of a model.glb's scratchee: Cycles, a low sun that shows the normal map.

  blender -b --factory-startup --python-exit-code 1 -P render_closeup.py -- MODEL.glb OUT.png FRAME NAME ZOOM [alone]

NAME: a substring of the scratchee object's name (the camera frames it); ZOOM: how much closer than a
view of its whole bounding box (1 = all of it); alone: hide the other parts (a scratcher that covers the
scratched faces).
"""
import sys

import bpy
import mathutils
import numpy

# Debian's NumPy no longer has np.bool, which this Blender's glTF importer uses (it was the builtin bool).
if "bool" not in numpy.__dict__:
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:]
glb, out, frame, name, zoom = args[:5]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
scene = bpy.context.scene
scene.frame_set(int(frame))
targets = [o for o in scene.objects if o.type == "MESH" and name in o.name] or \
    [o for o in scene.objects if o.type == "MESH"]
if "alone" in args[5:]:
    for o in scene.objects:
        if o.type == "MESH" and o not in targets:
            o.hide_render = True
mins = mathutils.Vector((1e30,) * 3)
maxs = mathutils.Vector((-1e30,) * 3)
for obj in targets:
    for corner in obj.bound_box:
        p = obj.matrix_world @ mathutils.Vector(corner)
        mins = mathutils.Vector(map(min, mins, p))
        maxs = mathutils.Vector(map(max, maxs, p))
centre = (mins + maxs) / 2
size = (maxs - mins).length / float(zoom)
cam = bpy.data.objects.new("closeup_camera", bpy.data.cameras.new("closeup_camera"))
scene.collection.objects.link(cam)
cam.location = centre + mathutils.Vector((0.3 * size, -0.5 * size, 0.75 * size))
cam.rotation_euler = (centre - cam.location).to_track_quat("-Z", "Y").to_euler()
scene.camera = cam
sun = bpy.data.objects.new("closeup_sun", bpy.data.lights.new("closeup_sun", "SUN"))
sun.data.energy = 4.0
sun.rotation_euler = (1.1, 0.0, 0.6)  # low: grooves catch the light
scene.collection.objects.link(sun)
world = bpy.data.worlds.new("closeup_world")
world.color = (0.05, 0.055, 0.06)
scene.world = world
scene.render.engine = "CYCLES"
scene.cycles.samples = 32
scene.cycles.device = "CPU"
scene.cycles.use_denoising = False
scene.render.resolution_x = 640
scene.render.resolution_y = 480
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
print("rendered", out)
