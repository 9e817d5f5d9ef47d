"""Runs inside Blender: one motion written twice, as glTF in metres and as FBX in centimetres.

A 10 cm box slides over a 1 m UV-mapped plate, its bottom 0.73 cm above it, from (-0.2937, -0.2113) to
(0.3071, 0.2489) m over frames 0..23 at 24 fps (object animation, linear keys). The positions are off
the texel grid and the gap off the surface sampling's spacing, so no contact lies exactly on a texel edge
or on the threshold. The FBX gets the units folded into the objects' transforms (FBX_SCALE_NONE): its
coordinates are in cm and it declares UnitScaleFactor 1 (1 cm per unit)."""
import sys

import bpy

out = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 24
scene.frame_start, scene.frame_end = 0, 23
bpy.ops.mesh.primitive_plane_add(size=1.0, location=(0, 0, 0))
plate = bpy.context.object
plate.name = plate.data.name = "plate"
bpy.ops.mesh.primitive_cube_add(size=0.1, location=(-0.2937, -0.2113, 0.0573))
pin = bpy.context.object
pin.name = pin.data.name = "pin"
for frame, (x, y) in ((0, (-0.2937, -0.2113)), (23, (0.3071, 0.2489))):
    pin.location = (x, y, 0.0573)
    pin.keyframe_insert("location", frame=frame)
for curve in pin.animation_data.action.fcurves:
    for key in curve.keyframe_points:
        key.interpolation = "LINEAR"
bpy.ops.export_scene.gltf(filepath=out + "/scene_m.glb", export_format="GLB", export_animations=True)
bpy.ops.export_scene.fbx(filepath=out + "/scene_cm.fbx", apply_unit_scale=True,
                         apply_scale_options="FBX_SCALE_NONE", bake_anim=True,
                         bake_anim_use_all_actions=False, bake_anim_use_nla_strips=False,
                         bake_anim_force_startend_keying=True, bake_anim_simplify_factor=0.0,
                         add_leaf_bones=False)
