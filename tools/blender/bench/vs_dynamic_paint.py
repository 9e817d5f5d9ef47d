"""One row of tools/blender/bench/vs_dynamic_paint.sh: the add-on's texel bake (cold: a new Evaluator,
the animation read again) and then Blender's Dynamic Paint proximity bake on the same scene (the test
scene of tests/blender/scratch_scene.py, frames 1-12) at the resolution given after `--`.

Dynamic Paint runs as a Blender job; its time is until its last frame's file is written. In `blender -b`
the job only ends when the script does, so one Blender process bakes it once."""
import glob
import os
import shutil
import sys
import tempfile
import time

import bpy

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "blender"))
import scratch_scene  # noqa: E402

OUT = tempfile.mkdtemp(prefix="texgraph-bench-")
bpy.ops.preferences.addon_install(filepath=os.path.abspath(os.environ["TEXGRAPH_BLENDER_ZIP"]), overwrite=True)
bpy.ops.preferences.addon_enable(module="texgraph_blender")
from texgraph_blender import bake  # noqa: E402

plate, parts, col = scratch_scene.build()
s = bpy.context.scene.texgraph
s.scratchee, s.scratcher_collection, s.uv_map = plate, col, "UVMap"
s.use_scene_frames = False
s.frame_start, s.frame_end = scratch_scene.FRAMES
s.threshold = scratch_scene.THRESHOLD
s.output_dir = os.path.join(OUT, "maps")


def ours(res):
    s.resolution = res
    bake._sessions.clear()  # cold: a new Evaluator, the animation read again
    t = time.perf_counter()
    bpy.ops.texgraph.bake()
    return time.perf_counter() - t, bake.last_job.seconds


def dynamic_paint(res):
    view = bpy.context.view_layer
    for o in parts:
        view.objects.active = o
        bpy.ops.object.modifier_add(type="DYNAMIC_PAINT")
        o.modifiers[-1].ui_type = "BRUSH"
        bpy.ops.dpaint.type_toggle(type="BRUSH")
        b = o.modifiers[-1].brush_settings
        b.paint_source, b.paint_distance, b.proximity_falloff = "DISTANCE", scratch_scene.THRESHOLD, "CONSTANT"
    view.objects.active = plate
    bpy.ops.object.modifier_add(type="DYNAMIC_PAINT")
    bpy.ops.dpaint.type_toggle(type="CANVAS")
    surf = plate.modifiers[-1].canvas_settings.canvas_surfaces[0]
    surf.surface_format, surf.image_resolution, surf.uv_layer = "IMAGE", res, "UVMap"
    surf.frame_start, surf.frame_end = scratch_scene.FRAMES
    out = os.path.join(OUT, f"dp{res}")
    shutil.rmtree(out, ignore_errors=True)
    surf.image_output_path = out
    view.update()
    bpy.context.scene.frame_set(1)
    last = os.path.join(out, f"paintmap{scratch_scene.FRAMES[1]:04d}.png")
    t = time.perf_counter()
    try:
        bpy.ops.dpaint.bake()
    except RuntimeError as e:
        # bpy.ops updates the view layer after the operator returns; with the bake job's thread already
        # evaluating the depsgraph, Blender refuses that update. The bake itself has started: wait for it.
        if "Dependency graph update requested during evaluation" not in str(e):
            raise
    while not os.path.exists(last):
        time.sleep(0.005)
    seconds = time.perf_counter() - t
    time.sleep(1.0)
    for o in parts + [plate]:
        o.modifiers.remove(o.modifiers[-1])
    return seconds


res = int(sys.argv[sys.argv.index("--") + 1])
t, stages = ours(res)
dp = dynamic_paint(res)
print(f"ROW {res} {t:.4f} {dp:.4f} " + ",".join(f"{k}={v:.3f}" for k, v in stages.items()), flush=True)
shutil.rmtree(OUT, ignore_errors=True)
os._exit(0)  # do not wait for Dynamic Paint's job to be collected
