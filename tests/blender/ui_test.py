"""The add-on with a window (Blender under Xvfb, run by run_ui.py): the bake as the UI runs it
(invoke: modal timer, frames read over several ticks, evaluation on a worker thread, progress in the
panel), Esc cancelling a bake, the panel drawing in Properties > Object and in the sidebar, and the
README's pictures: the panel and a Cycles render.

Blender runs its event loop here, so the steps are chained through bpy.app.timers."""
import math
import os
import sys
import traceback

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scratch_scene  # noqa: E402

ZIP = os.environ["TEXGRAPH_BLENDER_ZIP"]
OUT = os.environ["TEXGRAPH_TEST_OUT"]
failures = []
seen_status = set()
drawn = {}  # editor type -> times the texgraph panel's draw ran there
draw_errors = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def area(kind):
    win = bpy.context.window_manager.windows[0]
    return win, next(a for a in win.screen.areas if a.type == kind)


def invoke_bake():
    win, a = area("VIEW_3D")
    region = next(r for r in a.regions if r.type == "WINDOW")
    with bpy.context.temp_override(window=win, area=a, region=region):
        return bpy.ops.texgraph.bake("INVOKE_DEFAULT")


def wait_for(condition, what, seconds=120):
    """Yields timer delays until condition() holds; fails the test after `seconds`."""
    import time

    t = time.perf_counter()
    while not condition():
        if time.perf_counter() - t > seconds:
            raise RuntimeError(f"timed out: {what} within {seconds} s")
        yield 0.02


def steps():
    from texgraph_blender import bake

    s = bpy.context.scene.texgraph
    # 1. a modal bake
    bake.last_job = None
    r = invoke_bake()
    check(r == {"RUNNING_MODAL"}, f"the UI bake runs modally ({r})")
    def finished():
        if s.status:
            seen_status.add(s.status.split(" ")[0])
        return bake.last_job is not None

    yield from wait_for(finished, "the modal bake finished")
    check({"reading", "evaluating"} <= seen_status, f"progress shown while reading and evaluating ({seen_status})")
    check(bpy.data.images.get("plate_albedo") is not None, "the modal bake made plate_albedo")
    check(bake.last_job.seconds.get("read", 0) > 0 and bake.last_job.reader.done, "frames read under the timer")

    # 2. Esc while reading cancels and puts the frame back
    s.use_scene_frames = False
    s.frame_start, s.frame_end = 1, 400
    bpy.context.scene.frame_set(7)
    bake.last_job = None
    invoke_bake()
    yield 0.3
    win = bpy.context.window_manager.windows[0]
    win.event_simulate(type="ESC", value="PRESS")
    win.event_simulate(type="ESC", value="RELEASE")
    yield 0.5
    check(bake.last_job is None and not s.status, f"Esc cancelled the bake ({s.status!r})")
    check(bpy.context.scene.frame_current == 7, f"the frame is back to 7 ({bpy.context.scene.frame_current})")
    s.frame_start, s.frame_end = scratch_scene.FRAMES

    # 3. the panel in Properties > Object, for the README
    win, props = area("PROPERTIES")
    props.spaces[0].context = "OBJECT"
    bpy.context.view_layer.objects.active = bpy.data.objects["plate"]
    for o in bpy.context.view_layer.objects:
        o.select_set(o.name == "plate")
    win, view = area("VIEW_3D")
    space = view.spaces[0]
    space.show_region_ui = True
    space.shading.type = "MATERIAL"
    space.region_3d.view_location = (0, 0, 0)
    space.region_3d.view_distance = 3.6
    yield 0.5
    # The sidebar's texgraph tab (Blender 3.4 has no Python setter for the active tab): a click on it,
    # the fourth tab from the top of the region's right edge.
    ui = next(r for r in view.regions if r.type == "UI")
    x, y = ui.x + ui.width - 8, ui.y + ui.height - 165
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)
    win.event_simulate(type="LEFTMOUSE", value="PRESS", x=x, y=y)
    win.event_simulate(type="LEFTMOUSE", value="RELEASE", x=x, y=y)
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x - 600, y=y)
    yield 4.0  # EEVEE compiles the material's shaders
    shot = os.path.join(OUT, "blender_window.png")
    with bpy.context.temp_override(window=win):
        bpy.ops.screen.screenshot(filepath=shot)
    with bpy.context.temp_override(window=win, area=view):
        bpy.ops.screen.screenshot_area(filepath=os.path.join(OUT, "blender_view.png"))
    check(os.path.isfile(shot), "screenshots saved")
    check(drawn.get("PROPERTIES", 0) > 0 and drawn.get("VIEW_3D", 0) > 0 and not draw_errors,
          f"the panel draws in Properties > Object and in the sidebar (draws {drawn}, errors {draw_errors})")

    # 4. a Cycles render of the scene at mid-animation, for the README
    scene = bpy.context.scene
    cam = bpy.data.objects.new("view", bpy.data.cameras.new("view"))
    scene.collection.objects.link(cam)
    cam.location = (1.7, -1.9, 1.45)
    cam.rotation_euler = (math.radians(58), 0, math.radians(42))
    scene.camera = cam
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy = 3.0
    sun.rotation_euler = (math.radians(35), math.radians(10), math.radians(30))
    scene.collection.objects.link(sun)
    scene.world = scene.world or bpy.data.worlds.new("world")
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False  # Debian builds Cycles without OpenImageDenoise
    scene.cycles.device = "CPU"
    scene.render.resolution_x, scene.render.resolution_y = 640, 400
    scene.frame_set(6)
    scene.render.filepath = os.path.join(OUT, "blender_render.png")
    bpy.ops.render.render(write_still=True)
    check(os.path.isfile(scene.render.filepath), "render saved")


def run(gen):
    try:
        delay = next(gen)
        return delay
    except StopIteration:
        print(f"{len(failures)} failures" + (": " + "; ".join(failures) if failures else ""), flush=True)
        os._exit(1 if failures else 0)
    except Exception:
        traceback.print_exc()
        os._exit(1)


def start():
    try:
        begin()
    except Exception:
        traceback.print_exc()
        os._exit(1)


def watchdog():
    print("FAIL the UI test did not finish within 240 s", flush=True)
    os._exit(1)


def record_panel_draws():
    """Both panels call panels.draw: wrapped, it notes the editor it draws in and any exception."""
    from texgraph_blender import panels

    original = panels.draw

    def recording(layout, context):
        kind = context.space_data.type if context.space_data else None
        drawn[kind] = drawn.get(kind, 0) + 1
        try:
            original(layout, context)
        except Exception as e:
            draw_errors.append(f"{kind}: {e!r}")
            raise

    panels.draw = recording


def begin():
    bpy.app.timers.register(watchdog, first_interval=240)
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    bpy.ops.preferences.addon_enable(module="texgraph_blender")
    record_panel_draws()
    plate, parts, col = scratch_scene.build()
    s = bpy.context.scene.texgraph
    s.scratchee, s.scratcher_collection, s.uv_map = plate, col, "UVMap"
    s.threshold, s.resolution = scratch_scene.THRESHOLD, 256
    s.output_dir = os.path.join(OUT, "maps")
    gen = steps()
    bpy.app.timers.register(lambda: run(gen), first_interval=0.1)


bpy.context.preferences.view.show_splash = False  # read before the splash would open
bpy.app.timers.register(start, first_interval=0.5)
