"""A second test scene, built with bpy (imported inside Blender): a UV-mapped plate whose material has
an image on Base Color, brushed over frames 1-12 by two boxes moved by what the first scene does not
use:
- 'driven', a box whose x is a driver expression of the frame (no keys), along y = 0.5,
- 'shaped', a box whose vertices a keyed shape key slides by 0.8 in x, along y = -0.5.
Both move along +x. boxes(frame) gives their exact extents, for a brute-force distance."""
import os

import bpy
import numpy as np

FRAMES = (1, 12)
HALF = (0.1, 0.06, 0.05)  # the boxes' half extents
BOTTOM = 0.03  # the boxes' lowest point above the plate
DRIVER = "-0.6 + 0.08 * (frame - 1)"
SLIDE = 0.8


def driven_x(frame):
    return -0.6 + 0.08 * (frame - 1)


def shaped_x(frame):
    return -0.5 + SLIDE * (frame - FRAMES[0]) / (FRAMES[1] - FRAMES[0])


def boxes(frame):
    """[(lo, hi)] of the two boxes at `frame`, world space."""
    hx, hy, hz = HALF
    out = []
    for x, y in ((driven_x(frame), 0.5), (shaped_x(frame), -0.5)):
        out.append(((x - hx, y - hy, BOTTOM), (x + hx, y + hy, BOTTOM + 2 * hz)))
    return out


def base_pixels(res):
    """The Base Color image, (row from the bottom, column, RGBA): red ramps along x, green along y, so
    a flip either way shows; no channel near 1, so a brighter blend over it shows."""
    px = np.zeros((res, res, 4), np.float32)
    px[..., 0] = np.linspace(0.05, 0.7, res)[None, :]
    px[..., 1] = np.linspace(0.1, 0.5, res)[:, None]
    px[..., 2] = 0.15
    px[..., 3] = 1.0
    return px


def _box(name, location):
    bpy.ops.mesh.primitive_cube_add(size=2, location=location)
    obj = bpy.context.active_object
    obj.name = obj.data.name = name
    obj.scale = HALF
    bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
    return obj


def build(res, folder):
    """The plate, the two boxes; the Base Color image is saved as folder/artist_base.png."""
    for o in list(bpy.data.objects):  # the factory scene's cube, camera and light
        bpy.data.objects.remove(o)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FRAMES
    scene.render.fps = 24

    bpy.ops.mesh.primitive_plane_add(size=2)
    plate = bpy.context.active_object
    plate.name = plate.data.name = "plate"
    img = bpy.data.images.new("artist_base", res, res, alpha=False)
    img.pixels.foreach_set(base_pixels(res).reshape(-1))
    img.filepath_raw = os.path.join(folder, "artist_base.png")
    img.file_format = "PNG"
    img.save()
    mat = bpy.data.materials.new("painted")
    mat.use_nodes = True
    tex = mat.node_tree.nodes.new("ShaderNodeTexImage")
    tex.name = "artist_texture"
    tex.image = img
    mat.node_tree.links.new(tex.outputs["Color"], mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
    plate.data.materials.append(mat)

    driven = _box("driven", (0.0, 0.5, BOTTOM + HALF[2]))
    fc = driven.driver_add("location", 0)
    fc.driver.type = "SCRIPTED"
    fc.driver.expression = DRIVER  # a simple expression: evaluated without Python scripts enabled

    shaped = _box("shaped", (shaped_x(FRAMES[0]), -0.5, BOTTOM + HALF[2]))
    shaped.shape_key_add(name="Basis")
    key = shaped.shape_key_add(name="slide")
    for p in key.data:
        p.co.x += SLIDE
    for frame, value in ((FRAMES[0], 0.0), (FRAMES[1], 1.0)):
        key.value = value
        key.keyframe_insert("value", frame=frame)
    for fcurve in shaped.data.shape_keys.animation_data.action.fcurves:
        for k in fcurve.keyframe_points:
            k.interpolation = "LINEAR"
    return plate, driven, shaped
