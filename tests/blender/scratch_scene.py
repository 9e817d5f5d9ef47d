"""The test scene, built with bpy (imported inside Blender): a UV-mapped plate brushed by three parts
moved three ways, over frames 1-12:
- 'arm', a box whose location is keyed (left to right along y = 0.5),
- 'swing', a box deformed by an armature whose bone swings (an arc near y = 0.0),
- 'follower', a box with a Copy Location constraint on a keyed empty (along x = 0.6, in y).
The plate's material has an artist's RGB node on Base Color. Nothing here is symmetric, so a flipped
map shows."""
import math

import bpy

FRAMES = (1, 12)
THRESHOLD = 0.05
BOTTOM = 0.03  # the boxes' lowest point above the plate


def _box(name, size, location):
    bpy.ops.mesh.primitive_cube_add(size=1, location=location)
    obj = bpy.context.active_object
    obj.name = obj.data.name = name
    obj.scale = size
    bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
    return obj


def build():
    for o in list(bpy.data.objects):  # the factory scene's cube, camera and light
        bpy.data.objects.remove(o)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FRAMES
    scene.render.fps = 24

    bpy.ops.mesh.primitive_plane_add(size=2)
    plate = bpy.context.active_object
    plate.name = plate.data.name = "plate"
    mat = bpy.data.materials.new("painted")
    mat.use_nodes = True
    rgb = mat.node_tree.nodes.new("ShaderNodeRGB")
    rgb.name = "artist_color"
    rgb.outputs[0].default_value = (0.02, 0.03, 0.12, 1.0)
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    mat.node_tree.links.new(rgb.outputs[0], bsdf.inputs["Base Color"])
    bsdf.inputs["Roughness"].default_value = 0.6
    plate.data.materials.append(mat)

    arm = _box("arm", (0.3, 0.12, 0.1), (-0.6, 0.5, BOTTOM + 0.05))
    for frame, x in ((1, -0.6), (12, 0.35)):
        arm.location.x = x
        arm.keyframe_insert("location", frame=frame)

    # An armature whose single bone hangs down from z = 0.6; the box is at its tip, skinned to it.
    bpy.ops.object.armature_add(location=(0.0, 0.0, 0.6))
    rig = bpy.context.active_object
    rig.name = "rig"
    bpy.ops.object.mode_set(mode="EDIT")
    bone = rig.data.edit_bones[0]
    bone.head, bone.tail = (0, 0, 0), (0, 0, -0.5)
    bpy.ops.object.mode_set(mode="OBJECT")
    swing = _box("swing", (0.1, 0.16, 0.1), (0.0, 0.0, BOTTOM + 0.05))
    group = swing.vertex_groups.new(name=rig.data.bones[0].name)
    group.add(list(range(len(swing.data.vertices))), 1.0, "REPLACE")
    mod = swing.modifiers.new("Armature", "ARMATURE")
    mod.object = rig
    pb = rig.pose.bones[0]
    pb.rotation_mode = "XYZ"
    for frame, deg in ((1, -25.0), (12, 20.0)):
        pb.rotation_euler = (0.0, math.radians(deg), 0.0)
        pb.keyframe_insert("rotation_euler", frame=frame)

    bpy.ops.object.empty_add(location=(0.6, -0.85, BOTTOM + 0.05))
    target = bpy.context.active_object
    target.name = "target"
    for frame, y in ((1, -0.85), (12, -0.3)):
        target.location.y = y
        target.keyframe_insert("location", frame=frame)
    follower = _box("follower", (0.12, 0.12, 0.1), (0.0, 0.0, 0.0))
    c = follower.constraints.new("COPY_LOCATION")
    c.target = target

    col = bpy.data.collections.new("scratchers")
    scene.collection.children.link(col)
    for o in (arm, swing, follower):
        col.objects.link(o)
    return plate, [arm, swing, follower], col


def camera_over_plate(resolution):
    """An orthographic camera that sees exactly the plate: pixel (i, j) is texel (i, j)."""
    scene = bpy.context.scene
    cam = bpy.data.cameras.new("top")
    cam.type = "ORTHO"
    cam.ortho_scale = 2.0
    obj = bpy.data.objects.new("top", cam)
    obj.location = (0, 0, 3)
    scene.collection.objects.link(obj)
    scene.camera = obj
    sun = bpy.data.lights.new("sun", "SUN")
    sun.energy = 3.0
    sun_obj = bpy.data.objects.new("sun", sun)
    sun_obj.rotation_euler = (math.radians(30), 0, math.radians(20))
    scene.collection.objects.link(sun_obj)
    scene.render.resolution_x = scene.render.resolution_y = resolution
    scene.render.resolution_percentage = 100
    return obj
