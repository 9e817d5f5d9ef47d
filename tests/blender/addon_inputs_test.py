"""What the add-on takes from the scene, inside Blender (run by run_blender.py addon_inputs_test.py):
the settings' defaults (parts from the selection, the scene's frame range, texel mode, the output
folder beside the .blend), parts moved by a driver and by a shape key (counts against a brute-force
distance to the solid boxes), an image on Base Color used as the base, the directional and image
scratch looks re-baked from the same reading, one Evaluator per .blend, and Suggest Threshold."""
import math
import os
import shutil
import sys
import traceback

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import driven_scene  # noqa: E402

ZIP = os.environ["TEXGRAPH_BLENDER_ZIP"]
OUT = os.environ["TEXGRAPH_TEST_OUT"]
RES = 128
THRESHOLD = 0.05
SCENE_FRAMES = (2, 11)  # neither the keys' range nor the settings' own default (1-250)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def pixels(img):
    """(height, width, channels) float array, row 0 at the bottom as Blender stores it."""
    if not img.has_data:
        img.reload()
    a = np.empty(img.size[0] * img.size[1] * img.channels, np.float32)
    img.pixels.foreach_get(a)
    return a.reshape(img.size[1], img.size[0], img.channels)


def file_pixels(path):
    img = bpy.data.images.load(path, check_existing=False)
    px = pixels(img)
    bpy.data.images.remove(img)
    return px


def grow(mask, steps):
    """The mask and every texel within `steps` of it, diagonals counted as one step (a box's reach)."""
    m = mask.copy()
    for _ in range(steps):
        m[1:-1, 1:-1] |= m[:-2, 1:-1] | m[2:, 1:-1] | m[1:-1, :-2] | m[1:-1, 2:]
        m[1:-1, 1:-1] |= m[:-2, :-2] | m[:-2, 2:] | m[2:, :-2] | m[2:, 2:]
    return m


def brute_force_counts(frames):
    """Per texel (row from the bottom): the frames in which its centre on the plate (z = 0; the plate's
    UVs map [0, 1] to [-1, 1]) is within the threshold of a solid box, and the least |distance -
    threshold| over boxes and frames (how far the texel is from being decided the other way)."""
    c = (np.arange(RES) + 0.5) / RES * 2 - 1
    x, y = c[None, :], c[:, None]
    counts = np.zeros((RES, RES))
    margin = np.full((RES, RES), np.inf)
    for f in range(frames[0], frames[1] + 1):
        hit = np.zeros((RES, RES), bool)
        for lo, hi in driven_scene.boxes(f):
            ex = np.maximum(np.maximum(lo[0] - x, x - hi[0]), 0)
            ey = np.maximum(np.maximum(lo[1] - y, y - hi[1]), 0)
            d = np.sqrt(ex ** 2 + ey ** 2 + max(lo[2], 0) ** 2)
            hit |= d <= THRESHOLD
            margin = np.minimum(margin, np.abs(d - THRESHOLD))
        counts += hit
    return counts, margin


def install_addon():
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    bpy.ops.preferences.addon_enable(module="texgraph_blender")
    import texgraph_blender  # noqa: F401


def default_checks(s):
    check(s.output_dir == "//textures/scratch/",
          f"the output folder defaults to //textures/scratch/ ({s.output_dir!r})")
    check(s.use_scene_frames, "the frame range defaults to the scene's")
    check(s.mode == "TEXELS", f"the mode defaults to TEXELS ({s.mode})")
    check(s.scratcher is None and s.scratcher_collection is None and s.scratchee is None,
          "scratcher and scratchee default to empty (the selection)")
    check(s.base_color == "", "the base colour defaults to empty (the material's Base Color)")


def select(objects, active):
    for o in bpy.context.view_layer.objects:
        o.select_set(o in objects)
    bpy.context.view_layer.objects.active = active


def selection_checks(s, plate, driven, shaped):
    """From Selection: the active object is the scratchee, the one other selected object the scratcher
    (with two others, the scratcher stays empty: the bake takes the selection)."""
    select([plate, driven], plate)
    bpy.ops.texgraph.use_selection()
    check(s.scratchee == plate and s.scratcher == driven, "From Selection: scratchee the active, scratcher the other")
    select([plate, driven, shaped], plate)
    bpy.ops.texgraph.use_selection()
    check(s.scratchee == plate and s.scratcher is None, "From Selection with two others: the scratcher is left empty")
    s.scratchee = None


def suggest_checks(s, plate, driven):
    """1% of the smaller of the parts' sizes (their world bounding boxes' diagonals), by hand: the box
    is 0.2 x 0.12 x 0.1, the plate 2 x 2 x 0."""
    box, sheet = math.sqrt(0.2 ** 2 + 0.12 ** 2 + 0.1 ** 2), math.sqrt(2 ** 2 + 2 ** 2)
    cases = [(driven, plate, 1.0, 0.01 * box), (plate, driven, 1.0, 0.01 * box),
             (driven, plate, 3.0, 0.01 * min(3 * box, sheet)), (driven, plate, 12.0, 0.01 * sheet)]
    for scratcher, scratchee, scale, want in cases:
        scratcher.scale = (scale,) * 3
        bpy.context.view_layer.update()
        s.scratcher, s.scratchee = scratcher, scratchee
        r = bpy.ops.texgraph.suggest_threshold()
        check(r == {"FINISHED"} and abs(s.threshold - want) <= 1e-6 * want,
              f"Suggest Threshold, {scratcher.name} (scale {scale:g}) on {scratchee.name}: {s.threshold:.6g} "
              f"(by hand {want:.6g})")
        scratcher.scale = (1.0, 1.0, 1.0)
    bpy.context.view_layer.update()
    s.scratcher = s.scratchee = None
    s.threshold = THRESHOLD


def stroke_anisotropy(albedo, inner):
    """Mean |change| of the albedo's luminance across (along y) over along (along x) the strokes, on
    texel pairs inside them: lines that follow a motion along x vary across it, not along it."""
    lum = albedo[..., :3].mean(axis=2)
    across = np.abs(lum[1:, :] - lum[:-1, :])[inner[1:, :] & inner[:-1, :]].mean()
    along = np.abs(lum[:, 1:] - lum[:, :-1])[inner[:, 1:] & inner[:, :-1]].mean()
    return across / max(along, 1e-9)


def main():
    os.makedirs(OUT, exist_ok=True)
    install_addon()
    from texgraph_blender import bake

    s = bpy.context.scene.texgraph
    default_checks(s)
    plate, driven, shaped = driven_scene.build(RES, OUT)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = SCENE_FRAMES
    selection_checks(s, plate, driven, shaped)
    suggest_checks(s, plate, driven)

    # Nothing picked: the selection decides the parts, the scene the frames; the mode is left as is.
    select([plate, driven, shaped], plate)
    s.threshold, s.resolution = THRESHOLD, RES
    r = bpy.ops.texgraph.bake()
    job = bake.last_job
    check(r == {"FINISHED"}, f"the bake finished ({r})")
    check(sorted(o.name for o in job.scratchers) == ["driven", "shaped"] and job.scratchee == plate,
          f"the parts come from the selection ({[o.name for o in job.scratchers]} on {job.scratchee.name})")
    check(job.frames == SCENE_FRAMES, f"the frames are the scene's ({job.frames})")
    check(not job.warnings, f"no warnings ({job.warnings})")
    counts = pixels(bpy.data.images["plate_counts"])[..., 0]
    want, margin = brute_force_counts(SCENE_FRAMES)
    decided = margin > 2e-3  # farther than that from the threshold: float rounding cannot flip it
    ours, theirs = counts > 0, want > 0
    iou = (ours & theirs).sum() / max(1, (ours | theirs).sum())
    wrong = int((counts[decided] != want[decided]).sum())
    print(f"driver and shape key: {ours.sum()} texels covered, brute force {theirs.sum()}, IoU {iou:.4f}; "
          f"counts differ on {wrong} of {decided.sum()} decided texels (max count {want.max():g})")
    top, bottom = ours[RES * 3 // 4 - 2: RES * 3 // 4 + 2].sum(), ours[RES // 4 - 2: RES // 4 + 2].sum()
    check(top > 100 and bottom > 100, f"the driven box's stroke (y = 0.5: {top} texels) and the shape key's "
          f"(y = -0.5: {bottom})")
    check(wrong == 0 and want.max() >= 3, "counts equal the brute-force frame count on every decided texel")
    check(iou >= 0.98, f"covered texels' IoU with the brute force {iou:.4f} >= 0.98")

    # The Base Color image is the base: away from the strokes the albedo is that image, unflipped.
    base = file_pixels(os.path.join(OUT, "artist_base.png"))[..., :3]
    check(np.abs(base - driven_scene.base_pixels(RES)[..., :3]).max() < 1 / 255, "the artist's image saved as made")
    far = ~ours  # the texel graph masks the heat map by the counts
    random_albedo = pixels(bpy.data.images["plate_albedo"])[..., :3]
    err = float(np.abs(random_albedo[far] - base[far]).max())
    check(err < 1.5 / 255, f"the albedo away from the strokes is the Base Color image, unflipped (max diff {err:.5f})")
    nt = plate.active_material.node_tree
    mix = nt.nodes["texgraph.base_color"]
    check(nt.nodes.get("artist_texture") is not None
          and mix.inputs["Color1"].links[0].from_node.name == "artist_texture",
          "the artist's image node is kept, mixed under the albedo")
    inner = ours.copy()
    inner[1:-1, 1:-1] &= ours[:-2, 1:-1] & ours[2:, 1:-1] & ours[1:-1, :-2] & ours[1:-1, 2:]

    # Looks: the same reading, other scratches.
    s.look = "DIRECTIONAL"
    r = bpy.ops.texgraph.bake()
    job = bake.last_job
    directional = pixels(bpy.data.images["plate_albedo"])[..., :3]
    check(r == {"FINISHED"} and job.cached and job.reader is None,
          f"the directional look bakes from the same reading ({r}, {job.summary()})")
    changed = float((np.abs(directional - random_albedo).max(axis=2) > 2 / 255)[inner].mean())
    far_blurred = ~grow(ours, 3)  # its graph blurs the counts by a box of radius 3 before the heat map
    err = float(np.abs(directional[far_blurred] - base[far_blurred]).max())
    check(changed > 0.2 and err < 1.5 / 255,
          f"other scratches in the strokes ({100 * changed:.0f}% of their texels), the base away from them ({err:.5f})")
    a_dir, a_rand = stroke_anisotropy(directional, inner), stroke_anisotropy(random_albedo, inner)
    print(f"scratch lines' change across / along the motion: directional {a_dir:.2f}, random {a_rand:.2f}")
    check(a_dir > 1.5 and a_dir > 1.3 * a_rand, "the directional scratches run along the motion (x)")

    s.look = "IMAGE"
    white = bpy.data.images.new("white_scratches", RES, RES, alpha=False)
    white.pixels.foreach_set(np.ones(RES * RES * 4, np.float32))
    white.filepath_raw = os.path.join(OUT, "white_scratches.png")
    white.file_format = "PNG"
    white.save()
    s.scratch_image = white.filepath_raw
    r = bpy.ops.texgraph.bake()
    job = bake.last_job
    check(r == {"FINISHED"} and job.cached and job.reader is None
          and not {"scene", "sample", "contacts", "hist"} & set(job.computed),
          f"the image look bakes from the same reading, the contacts cache hits (computed {job.computed})")
    imaged = pixels(bpy.data.images["plate_albedo"])[..., :3]
    # White scratches over the base: brighter in every channel wherever a contact is (the padding
    # makes them at least 20% opaque there), the base itself elsewhere.
    gain = (imaged - base) / np.maximum(1 - base, 1e-6)
    err = float(np.abs(imaged[far] - base[far]).max())
    print(f"image look: on the covered texels the albedo moves toward white by at least "
          f"{gain[ours].min():.3f} of the way; away from them it differs from the base by {err:.5f}")
    check(gain[ours].min() > 0.15 and err < 1.5 / 255, "white scratch imagery brightens exactly the covered texels")
    s.look = "RANDOM"

    # One Evaluator per .blend: kept across bakes, another after Save As (a new cache, read again).
    first = bake.last_job.session.evaluator
    bpy.ops.texgraph.bake()
    check(bake.last_job.session.evaluator is first and bake.last_job.cached, "the same Evaluator for the same .blend")
    shutil.rmtree(os.path.join(OUT, "textures"), ignore_errors=True)
    blend = os.path.join(OUT, "inputs.blend")
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    r = bpy.ops.texgraph.bake()
    job = bake.last_job
    second = job.session.evaluator
    check(r == {"FINISHED"} and second is not first and not job.cached,
          "after Save As another Evaluator, and the animation is read again")
    bpy.ops.texgraph.bake()
    check(bake.last_job.session.evaluator is second and bake.last_job.cached, "which the next bake keeps")
    saved = os.path.join(OUT, "textures", "scratch")
    names = sorted(os.listdir(saved)) if os.path.isdir(saved) else []
    check({"albedo.png", "counts.exr", "normal.png"} <= set(names),
          f"the maps are in //textures/scratch/ beside the .blend ({saved}: {names})")
    again = pixels(bpy.data.images["plate_counts"])[..., 0]
    check(np.array_equal(again, counts), "the re-read animation gives the same counts")


try:
    main()
except Exception:
    traceback.print_exc()
    failures.append("exception")
print(f"{len(failures)} failures" + (": " + "; ".join(failures) if failures else ""))
sys.exit(1 if failures else 0)
