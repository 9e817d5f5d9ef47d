"""The add-on inside Blender (run by run_blender.py: blender -b --factory-startup --python-exit-code 1
--python addon_test.py). Installs the zip as a user would, builds the scene of scratch_scene.py, bakes,
and checks the result against Blender's own Dynamic Paint proximity bake of the same scene, the
material nodes, and a Cycles render. Prints TIMING lines for the bake beside Dynamic Paint."""
import glob
import os
import shutil
import sys
import time
import traceback

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scratch_scene  # noqa: E402

ZIP = os.environ["TEXGRAPH_BLENDER_ZIP"]
OUT = os.environ["TEXGRAPH_TEST_OUT"]
RES = 256
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def pixels(img):
    """(height, width, channels) float array, row 0 at the bottom as Blender stores it."""
    if not img.has_data:
        img.reload()
    a = np.empty(img.size[0] * img.size[1] * img.channels, np.float32)
    img.pixels.foreach_get(a)
    return a.reshape(img.size[1], img.size[0], img.channels)


def install_addon():
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    bpy.ops.preferences.addon_enable(module="texgraph_blender")
    import texgraph_blender  # noqa: F401

    check(hasattr(bpy.types.Scene, "texgraph") and hasattr(bpy.ops.texgraph, "bake"),
          "the zip installs and registers scene.texgraph and bpy.ops.texgraph.bake")
    installed = os.path.dirname(sys.modules["texgraph_blender"].__file__)
    check(installed.startswith(bpy.utils.user_resource("SCRIPTS")), f"installed in the user add-ons ({installed})")


def settings_for(plate, col):
    s = bpy.context.scene.texgraph
    s.scratchee = plate
    s.scratcher_collection = col
    s.uv_map = "UVMap"
    s.use_scene_frames = False
    s.frame_start, s.frame_end = scratch_scene.FRAMES
    s.threshold = scratch_scene.THRESHOLD
    s.mode = "TEXELS"
    s.resolution = RES
    s.output_dir = os.path.join(OUT, "maps")
    return s


def dynamic_paint(plate, parts):
    """Blender's own proximity bake: covered texels of the plate over the same frames."""
    view = bpy.context.view_layer
    for o in parts:
        view.objects.active = o
        bpy.ops.object.modifier_add(type="DYNAMIC_PAINT")
        o.modifiers[-1].ui_type = "BRUSH"
        bpy.ops.dpaint.type_toggle(type="BRUSH")
        b = o.modifiers[-1].brush_settings
        b.paint_source = "DISTANCE"
        b.paint_distance = scratch_scene.THRESHOLD
        b.proximity_falloff = "CONSTANT"
    view.objects.active = plate
    bpy.ops.object.modifier_add(type="DYNAMIC_PAINT")
    bpy.ops.dpaint.type_toggle(type="CANVAS")
    surf = plate.modifiers[-1].canvas_settings.canvas_surfaces[0]
    surf.surface_format = "IMAGE"
    surf.image_resolution = RES
    surf.uv_layer = "UVMap"
    surf.frame_start, surf.frame_end = scratch_scene.FRAMES
    surf.use_antialiasing = False
    surf.image_output_path = os.path.join(OUT, "dynamic_paint")
    shutil.rmtree(surf.image_output_path, ignore_errors=True)
    view.update()  # the canvas finds its brushes through the depsgraph's relations
    bpy.context.scene.frame_set(scratch_scene.FRAMES[0])
    last = os.path.join(OUT, "dynamic_paint", f"paintmap{scratch_scene.FRAMES[1]:04d}.png")
    t = time.perf_counter()
    try:
        bpy.ops.dpaint.bake()
    except RuntimeError as e:
        # bpy.ops updates the view layer after the operator returns; with the bake job's thread already
        # evaluating the depsgraph, Blender refuses that update. The bake itself has started: wait for it.
        if "Dependency graph update requested during evaluation" not in str(e):
            raise
    # The bake runs as a Blender job (a thread); the last frame's file marks its end.
    while not os.path.exists(last) and time.perf_counter() - t < 120:
        time.sleep(0.01)
    seconds = time.perf_counter() - t
    print(f"dynamic paint: {len(glob.glob(os.path.join(OUT, 'dynamic_paint', '*')))} files after {seconds:.2f} s")
    time.sleep(0.5)  # the job writes the file, then ends
    img = bpy.data.images.load(last)
    alpha = pixels(img)[..., 3]
    bpy.data.images.remove(img)
    for o in parts + [plate]:  # leave the scene as it was
        o.modifiers.remove(o.modifiers[-1])
    return alpha > 0, seconds, last


def material_checks(plate):
    nt = plate.active_material.node_tree
    frame = nt.nodes.get("texgraph")
    check(frame is not None and frame.type == "FRAME", "a node frame 'texgraph' is on the material")
    bsdf = nt.nodes["Principled BSDF"]
    base_src = bsdf.inputs["Base Color"].links[0].from_node
    check(base_src.name == "texgraph.base_color" and base_src.parent == frame, "Base Color comes from texgraph's mix")
    c1 = base_src.inputs["Color1"].links
    check(bool(c1) and c1[0].from_node.name == "artist_color", "the artist's colour is mixed under the albedo")
    albedo = base_src.inputs["Color2"].links[0].from_node.image
    check(albedo.name == "plate_albedo" and albedo.colorspace_settings.name == "sRGB", "plate_albedo, sRGB")
    fac = base_src.inputs["Fac"].links[0].from_node
    check(fac.image.name == "plate_heatmap", "the mix factor is the heat map's alpha")
    nm = bsdf.inputs["Normal"].links[0].from_node
    check(nm.type == "NORMAL_MAP" and nm.space == "TANGENT" and nm.uv_map == "UVMap", "a tangent Normal Map node on UVMap")
    nimg = nm.inputs["Color"].links[0].from_node.image
    check(nimg.name == "plate_normal" and nimg.colorspace_settings.name == "Non-Color", "plate_normal, Non-Color")
    rough = bsdf.inputs["Roughness"].links[0].from_node
    rimg = rough.inputs["Color2"].links[0].from_node.image
    check(rimg.name == "plate_roughness" and rimg.colorspace_settings.name == "Non-Color", "plate_roughness, Non-Color")
    check(abs(rough.inputs["Color1"].default_value[0] - 0.6) < 1e-6, "the artist's roughness value is kept under it")
    for name in ("plate_counts", "plate_density", "plate_height"):
        img = bpy.data.images.get(name)
        check(img is not None and img.colorspace_settings.name == "Non-Color", f"{name}, Non-Color")
    files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(OUT, "maps", "*")))
    check({"albedo.png", "normal.png", "roughness.png", "counts.exr"} <= set(files), f"maps saved: {files}")
    return sorted(n.name for n in nt.nodes)


def render(parts, name):
    """Luminance of a Cycles render of the plate from above (pixel (i, j) is texel (i, j)), the parts
    hidden so only the plate's material shows."""
    scene = bpy.context.scene
    if scene.camera is None:
        scratch_scene.camera_over_plate(RES)
    for o in parts:
        o.hide_render = True
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 4
    scene.cycles.use_denoising = False
    scene.cycles.seed = 1
    scene.frame_set(scratch_scene.FRAMES[0])
    scene.render.filepath = os.path.join(OUT, name)
    t = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"TIMING cycles render {RES}x{RES}, 4 samples: {time.perf_counter() - t:.2f} s")
    img = bpy.data.images.load(scene.render.filepath)
    lum = pixels(img)[..., :3].mean(axis=2)
    bpy.data.images.remove(img)
    for o in parts:
        o.hide_render = False
    return lum


def render_checks(before, after, counts):
    """The render with the bake against the artist's material before it: brighter on the scratch lines
    (texels one texel inside the strokes where the baked albedo is brighter than the base colour; the
    scratch pattern covers only part of a stroke), unchanged three texels away from the strokes."""
    diff = after - before
    albedo = pixels(bpy.data.images["plate_albedo"])[..., :3].mean(axis=2)
    base = pixels(bpy.data.images.load(os.path.join(OUT, "maps", "texgraph_base.png")))[..., :3].mean(axis=2)
    hit = counts > 0
    inner = hit.copy()
    inner[1:-1, 1:-1] &= hit[:-2, 1:-1] & hit[2:, 1:-1] & hit[1:-1, :-2] & hit[1:-1, 2:]
    far = ~hit
    for _ in range(3):
        far[1:-1, 1:-1] &= far[:-2, 1:-1] & far[2:, 1:-1] & far[1:-1, :-2] & far[1:-1, 2:]
    lines = inner & (albedo > base + 0.1)
    check(lines.sum() > 0.02 * inner.sum(), f"scratch lines on {lines.sum()} of {inner.sum()} stroke texels")
    lit_inner = float((diff[lines] > 0.02).mean())
    lit_far = float((np.abs(diff[far]) > 0.02).mean())
    print(f"render: brighter by > 0.02 on {100 * lit_inner:.1f}% of the scratch lines; changed on "
          f"{100 * lit_far:.2f}% of the others")
    check(lit_inner > 0.9, "the scratch lines light up in the render where the contacts are")
    check(lit_far < 0.02, "texels away from the contacts look as the artist's material did")
    check(float(diff[inner].mean()) > 5 * float(np.abs(diff[far]).mean()) + 0.005,
          f"the strokes brighten on average ({diff[inner].mean():.4f} against {np.abs(diff[far]).mean():.4f})")


def dp_mismatch_explained(plate, parts, ours, dp):
    """Texels where the two bakes disagree: their distance to the nearest part over the frames, by
    Blender's own BVH, must be within 3% of the threshold (the texel is on the boundary)."""
    from mathutils import Vector
    from mathutils.bvhtree import BVHTree

    ys, xs = np.nonzero(ours != dp)
    best = np.full(len(ys), np.inf)
    for f in range(scratch_scene.FRAMES[0], scratch_scene.FRAMES[1] + 1):
        bpy.context.scene.frame_set(f)
        dg = bpy.context.evaluated_depsgraph_get()
        for p in parts:
            ev = p.evaluated_get(dg)
            tree, inv = BVHTree.FromObject(p, dg), ev.matrix_world.inverted()
            for k, (y, x) in enumerate(zip(ys, xs)):
                u, v = (x + 0.5) / RES, (y + 0.5) / RES  # Blender's row 0 is v = 0
                hit = tree.find_nearest(inv @ Vector((2 * u - 1, 2 * v - 1, 0.0)))
                if hit[3] is not None:
                    best[k] = min(best[k], hit[3])
    bpy.context.scene.frame_set(scratch_scene.FRAMES[0])
    rel = np.abs(best / scratch_scene.THRESHOLD - 1)
    print(f"disagreeing texels: {len(ys)}, their distance / threshold - 1 at most {rel.max() if len(rel) else 0:.4f}")
    check(len(ys) == 0 or rel.max() <= 0.03, "every texel the bakes disagree on is within 3% of the threshold")


def plate_texels(plate, uv_name, res, points):
    """Texel (column, row from the bottom, as Blender stores images) of each point (x, y) of the plate
    (z = 0, identity transform), through the plate's UV map `uv_name`: barycentric coordinates in the
    loop triangle that holds it, the corners' UVs interpolated."""
    mesh = plate.data
    mesh.calc_loop_triangles()
    uv = mesh.uv_layers[uv_name].data
    out = np.full((len(points), 2), -1, np.int64)
    for lt in mesh.loop_triangles:
        a, b, c = (np.array(mesh.vertices[v].co[:2]) for v in lt.vertices)
        m = np.array([b - a, c - a]).T
        if abs(np.linalg.det(m)) < 1e-12:
            continue
        st = np.linalg.solve(m, (points - a).T).T
        w = np.column_stack([1 - st.sum(axis=1), st])
        inside = (w >= -1e-9).all(axis=1) & (out[:, 0] < 0)
        corner = np.array([uv[l].uv[:] for l in lt.loops])  # noqa: E741
        t = w[inside] @ corner
        out[inside] = np.clip((t * res).astype(np.int64), 0, res - 1)
    return out


def generated_layout_checks(plate, ours):
    """The plate without its UV map: the bake offers and uses texgraph's generated layout, stores it as
    the UV map 'texgraph', connects the images through it, and the strokes land where the motion puts
    them: sampled over the plate, a point is covered through the new UV map where it was covered
    through the artist's UVMap (boundary texels differ, the two texel grids are not aligned)."""
    from texgraph_blender import bake

    s = bpy.context.scene.texgraph
    plate.data.uv_layers.remove(plate.data.uv_layers["UVMap"])
    s.uv_map = ""
    bpy.context.view_layer.update()
    r = bpy.ops.texgraph.bake()
    check(r == {"FINISHED"}, f"a UV-less scratchee bakes ({r})")
    job = bake.last_job
    check(any("has no UV map: texgraph generates" in w for w in job.warnings),
          "the bake says it uses a generated layout")
    check("texgraph" in plate.data.uv_layers, "the generated layout is on the mesh as the UV map 'texgraph'")
    nt = plate.active_material.node_tree
    uv_nodes = [n for n in nt.nodes if n.type == "UVMAP" and n.name.startswith("texgraph.")]
    check(bool(uv_nodes) and all(n.uv_map == "texgraph" for n in uv_nodes),
          "the baked images read the 'texgraph' UV map")
    nm = nt.nodes["Principled BSDF"].inputs["Normal"].links[0].from_node
    check(nm.uv_map == "texgraph", "the Normal Map node uses the 'texgraph' UV map")
    uv = np.empty(len(plate.data.loops) * 2, np.float32)
    plate.data.uv_layers["texgraph"].data.foreach_get("uv", uv)
    check(uv.min() >= 0 and uv.max() <= 1 and np.ptp(uv) > 0.5, f"the layout fills the square (UVs {uv.min():.3f}-{uv.max():.3f})")
    gen = pixels(bpy.data.images["plate_counts"])[..., 0] > 0
    # The artist's UVMap was the plane's default: texel (i, j) at (2 (i + 0.5) / RES - 1, 2 (j + 0.5) / RES - 1).
    n = 200
    g = (np.arange(n) + 0.5) / n * 2 - 1
    pts = np.array([(x, y) for y in g for x in g])
    orig = np.clip(((pts + 1) / 2 * RES).astype(np.int64), 0, RES - 1)
    was = ours[orig[:, 1], orig[:, 0]]
    tex = plate_texels(plate, "texgraph", RES, pts)
    check((tex >= 0).all(), "every sampled point of the plate has a texel through the generated UVs")
    now = gen[tex[:, 1], tex[:, 0]]
    iou = float((was & now).sum()) / max(1, float((was | now).sum()))
    print(f"generated layout: {was.sum()} of {len(pts)} plate points covered through UVMap, {now.sum()} through "
          f"the generated UVs, IoU {iou:.4f}")
    check(was.sum() > 1000 and iou >= 0.9, f"the strokes are where the motion puts them through the generated UVs (IoU {iou:.4f})")
    far = np.array([[-0.9, -0.9], [0.9, 0.9]])
    tex_far = plate_texels(plate, "texgraph", RES, far)
    check(not gen[tex_far[:, 1], tex_far[:, 0]].any(), "the plate's far corners stay untouched")


def progress_checks():
    """The bake's progress, as the modal operator shows it: half for reading the frames, then the mean
    of the nodes' own fractions, so it rises node by node instead of jumping to 100% when the first
    node (the scene) is done."""
    from texgraph_blender import bake

    class Recorded(bake.BakeJob):
        @property
        def progress(self):
            return self._progress

        @progress.setter
        def progress(self, value):
            self._progress = value
            self.__dict__.setdefault("history", []).append(value)

    bake._sessions.clear()  # cold: the frames are read and every node computes
    job = Recorded(bpy.context)
    while not job.read(frames_per_step=3):  # as the modal timer reads them
        pass
    job.prepare()
    reading = list(job.history)
    job.evaluate()
    evaluating = job.history[len(reading):]
    print(f"progress: reading {[round(v, 3) for v in reading]}, evaluating {[round(v, 3) for v in evaluating]}")
    h = job.history
    check(all(a <= b for a, b in zip(h, h[1:])), "the progress never goes back")
    check(abs(reading[-1] - 0.5) < 1e-9 and len(set(reading)) >= 5, "reading the frames takes the first half, in steps")
    check(len(evaluating) > 0 and evaluating[0] < 0.6 and abs(evaluating[-1] - 1.0) < 1e-9,
          "evaluating starts near half and ends at 100%")
    check(len({v for v in evaluating if 0.5 < v < 1.0}) >= 5, "the evaluation's progress rises node by node")


def main():
    os.makedirs(OUT, exist_ok=True)
    install_addon()
    plate, parts, col = scratch_scene.build()
    before = render(parts, "render_before.png")
    s = settings_for(plate, col)
    from texgraph_blender import bake

    t = time.perf_counter()
    r = bpy.ops.texgraph.bake()
    ours_seconds = time.perf_counter() - t
    check(r == {"FINISHED"}, f"the bake finished ({r})")
    job = bake.last_job
    print("bake stages:", {k: round(v, 3) for k, v in job.seconds.items()})
    counts = pixels(bpy.data.images["plate_counts"])[..., 0]
    ours = counts > 0

    nodes_first = material_checks(plate)

    # Changing the look only: the animation is not read again and the contacts are cache hits.
    s.padding = 0.5
    t = time.perf_counter()
    bpy.ops.texgraph.bake()
    job2 = bake.last_job
    print(f"TIMING re-bake after a padding change: {time.perf_counter() - t:.2f} s (computed {job2.computed})")
    check(job2.cached, "a look-only change reuses the animation read")
    check(not {"scene", "sample", "contacts", "hist"} & set(job2.computed), "scene, samples, contacts are cache hits")
    check("albedo" in job2.computed, "the albedo is recomputed")
    check(sorted(n.name for n in plate.active_material.node_tree.nodes) == nodes_first,
          "baking again replaces texgraph's nodes: the same node set, the artist's nodes kept")
    dp, dp_seconds, dp_file = dynamic_paint(plate, parts)
    inter, union = np.logical_and(ours, dp).sum(), np.logical_or(ours, dp).sum()
    iou = inter / union
    print(f"coverage: ours {ours.sum()} texels, Dynamic Paint {dp.sum()} ({dp_file}), IoU {iou:.4f}")
    print(f"TIMING texgraph bake {RES}x{RES}, 12 frames: {ours_seconds:.2f} s; "
          f"Dynamic Paint proximity bake, same scene and resolution: {dp_seconds:.2f} s")
    check(dp.sum() > 500, "Dynamic Paint painted something")
    check(iou >= 0.98, f"IoU of covered texels with Dynamic Paint {iou:.4f} >= 0.98")
    dp_mismatch_explained(plate, parts, ours, dp)
    # Each part left its own stroke: the three are in different thirds of the plate.
    rows = np.nonzero(ours.any(axis=1))[0]
    check(ours[int(0.75 * RES) - 2: int(0.75 * RES) + 2].any(), "the keyed arm's stroke (y = 0.5)")
    check(ours[RES // 2 - 2: RES // 2 + 2].any(), "the armature-driven swing's stroke (y = 0)")
    check(ours[:, int(0.8 * RES)].any(), "the constraint-driven follower's stroke (x = 0.6)")
    del rows

    # Moving a part invalidates the reading.
    parts[0].location.z += 0.0  # no change in value, but an edit of the object
    parts[0].keyframe_insert("location", frame=6)
    bpy.context.view_layer.update()
    job3 = bake.BakeJob(bpy.context)
    check(not job3.cached, "an edit of a part's animation makes the next bake read the animation again")

    # Checks before baking.
    from texgraph_blender import checks

    s.frame_end = 40
    p = checks.check(s, parts, plate, "UVMap", (1, 40))
    check(any("go past the animation (keys at 1-12)" in w for w in p.warnings), "frames past the animation warn")
    s.frame_end = 12
    p = checks.check(s, parts, plate, "UVMap", (1, 12))
    check(not p.warnings, f"no warnings for the test scene ({p.warnings})")
    s.threshold = 1.0
    check(any("threshold" in w for w in checks.check(s, parts, plate, "UVMap", (1, 12)).warnings),
          "a threshold of half the plate warns")
    s.threshold = scratch_scene.THRESHOLD
    parts[0].scale = (1.0, 2.0, 1.0)
    bpy.context.view_layer.update()
    check(any("non-uniform scale" in w for w in checks.check(s, parts, plate, "UVMap", (1, 12)).warnings),
          "unapplied non-uniform scale warns")
    parts[0].scale = (1.0, 1.0, 1.0)
    bpy.context.view_layer.update()
    bpy.ops.mesh.primitive_plane_add(size=1, location=(3, 3, 0))
    bare = bpy.context.active_object
    bare.data.uv_layers.remove(bare.data.uv_layers[0])
    p = checks.check(s, parts, bare, "", (1, 12))
    check(not p.errors and any("has no UV map: texgraph generates a UV layout" in w for w in p.warnings),
          f"a scratchee without UVs is offered the generated layout before baking ({p.errors}, {p.warnings})")
    bpy.data.objects.remove(bare)
    # Zero contacts: the plate 0.5 below its place; the closest approach is 0.5 + 0.03 (the boxes'
    # lowest point at rest), reached by the keyed arm or the follower.
    plate.location.z = -0.5
    bpy.ops.texgraph.bake()
    w = [x for x in bake.last_job.warnings if x.startswith("no contacts")]
    check(bool(w) and "closest approach was 0.53 " in w[0], f"zero contacts warn with the closest approach ({w})")
    plate.location.z = 0.0

    # Surface sampling: points spread over the parts map to their closest points on the plate, so
    # they cover the parts' footprints (the texel mode adds the threshold's margin around them):
    # inside the texel coverage, give or take the splat's reach, and a good part of it.
    s.mode = "SURFACE"
    bpy.ops.texgraph.bake()
    surface = pixels(bpy.data.images["plate_counts"])[..., 0] > 0
    near = ours.copy()
    for _ in range(3):
        near[1:-1, 1:-1] |= near[:-2, 1:-1] | near[2:, 1:-1] | near[1:-1, :-2] | near[1:-1, 2:]
    print(f"surface mode: {surface.sum()} texels, {(surface & ~near).sum()} more than 3 texels outside texel mode's")
    check(not (surface & ~near).any() and (surface & ours).sum() > 0.3 * ours.sum(),
          "surface mode covers the texel mode's strokes")
    s.mode = "TEXELS"
    s.padding = 0.2
    bpy.ops.texgraph.bake()

    render_checks(before, render(parts, "render.png"), counts)
    generated_layout_checks(plate, ours)
    progress_checks()
    bpy.ops.wm.save_as_mainfile(filepath=os.path.join(OUT, "scene.blend"))


try:
    main()
except Exception:
    traceback.print_exc()
    failures.append("exception")
print(f"{len(failures)} failures" + (": " + "; ".join(failures) if failures else ""))
sys.exit(1 if failures else 0)
