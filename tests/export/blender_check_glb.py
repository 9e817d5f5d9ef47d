# Imports a .glb with Blender's own glTF importer and checks what texgraph's writer promises:
#   blender -b --factory-startup --python-exit-code 1 -P blender_check_glb.py -- FILE.glb [options]
#   --textured OBJECT       OBJECT's material has base colour, normal map, roughness and metallic textures linked
#   --animated OBJECT       OBJECT moves between the first and last frame of the imported animation
#   --probe OBJECT X,Y,Z R,G,B  the base colour texture, sampled at the UV of OBJECT's vertex nearest the world
#                           point X,Y,Z, is R,G,B (0..1, within 0.1): the UVs and the image orientation agree
#   --render OUT.png --frame F [--view top]  renders a small Cycles image of the scene (obliquely, or from above)
# Exits 1 with a message on the first failed check.
import sys

import bpy
import mathutils
import numpy

# Debian 12's Blender 3.4 runs on the system NumPy 1.24, which dropped the np.bool alias that the bundled
# glTF importer still uses for smooth shading flags (np.bool was exactly the builtin bool).
if not hasattr(numpy, "bool") or numpy.bool is not bool:
    try:
        numpy.bool
    except AttributeError:
        numpy.bool = bool

argv = sys.argv[sys.argv.index("--") + 1:]
path = argv[0]
opts = {}
i = 1
while i < len(argv):
    key = argv[i]
    if key in ("--probe",):
        opts.setdefault(key, []).append(argv[i + 1:i + 4])
        i += 4
    else:
        opts.setdefault(key, []).append(argv[i + 1])
        i += 2


def fail(msg):
    print("CHECK FAILED: " + msg)
    sys.exit(1)


bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
print("imported %s: objects %s" % (path, sorted(o.name for o in bpy.data.objects)))


def find_object(name):
    obj = bpy.data.objects.get(name)
    if obj is None:
        fail("no object '%s' after import (have %s)" % (name, sorted(o.name for o in bpy.data.objects)))
    return obj


def upstream_image(socket, seen=None):
    """The image of the first Image Texture node feeding `socket` (through any nodes), or None."""
    for link in socket.links:
        node = link.from_node
        if node.type == "TEX_IMAGE" and node.image is not None:
            return node.image
        for inp in node.inputs:
            img = upstream_image(inp)
            if img is not None:
                return img
    return None


def principled(obj):
    for slot in obj.material_slots:
        mat = slot.material
        if mat and mat.use_nodes:
            for node in mat.node_tree.nodes:
                if node.type == "BSDF_PRINCIPLED":
                    return mat, node
    fail("object '%s' has no Principled BSDF material" % obj.name)


for name in opts.get("--textured", []):
    obj = find_object(name)
    mat, bsdf = principled(obj)
    for socket in ("Base Color", "Normal", "Roughness", "Metallic"):
        img = upstream_image(bsdf.inputs[socket])
        if img is None:
            fail("material '%s' of '%s': no texture linked to %s" % (mat.name, name, socket))
        print("  %s.%s <- image '%s' %dx%d" % (mat.name, socket, img.name, img.size[0], img.size[1]))
        if img.size[0] == 0 or img.size[1] == 0:
            fail("image '%s' linked to %s did not decode" % (img.name, socket))
    normal_link = bsdf.inputs["Normal"].links[0].from_node
    if normal_link.type != "NORMAL_MAP":
        fail("the Normal input is fed by %s, not a Normal Map node" % normal_link.type)

scene = bpy.context.scene
for name in opts.get("--animated", []):
    obj = find_object(name)
    if not bpy.data.actions:
        fail("no animation imported")
    f0, f1 = scene.frame_start, scene.frame_end
    scene.frame_set(f0)
    p0 = obj.matrix_world.translation.copy()
    m0 = obj.matrix_world.copy()
    scene.frame_set((f0 + f1) // 2)
    m1 = obj.matrix_world.copy()
    delta = max(abs(m0[r][c] - m1[r][c]) for r in range(4) for c in range(4))
    print("  '%s' frames %d..%d, world matrix change to mid frame %.4f" % (name, f0, f1, delta))
    if delta < 1e-3:
        fail("'%s' does not move in the imported animation" % name)

for name, point, rgb in opts.get("--probe", []):
    obj = find_object(name)
    target = mathutils.Vector([float(v) for v in point.split(",")])
    want = [float(v) for v in rgb.split(",")]
    scene.frame_set(scene.frame_start)
    mesh = obj.data
    best = min(mesh.vertices, key=lambda v: (obj.matrix_world @ v.co - target).length)
    loop = next(l for l in mesh.loops if l.vertex_index == best.index)
    uv = mesh.uv_layers.active.data[loop.index].uv
    _, bsdf = principled(obj)
    img = upstream_image(bsdf.inputs["Base Color"])
    w, h = img.size
    # Blender's UV origin is the image's bottom-left and its pixel rows start at the bottom.
    x = min(w - 1, max(0, int(uv[0] * w)))
    y = min(h - 1, max(0, int(uv[1] * h)))
    px = list(img.pixels[(y * w + x) * 4:(y * w + x) * 4 + 3])
    print("  probe %s vertex %s uv (%.3f, %.3f) -> pixel (%d, %d) = %s, want %s" %
          (name, tuple(round(c, 3) for c in (obj.matrix_world @ best.co)), uv[0], uv[1], x, y,
           [round(c, 3) for c in px], want))
    if max(abs(a - b) for a, b in zip(px, want)) > 0.1:
        fail("the base colour at the probe is %s, expected %s" % (px, want))

if "--render" in opts:
    out = opts["--render"][0]
    frame = int(opts.get("--frame", [scene.frame_start])[0])
    scene.frame_set(frame)
    mins = mathutils.Vector((1e30,) * 3)
    maxs = mathutils.Vector((-1e30,) * 3)
    for obj in scene.objects:
        if obj.type == "MESH":
            for corner in obj.bound_box:
                p = obj.matrix_world @ mathutils.Vector(corner)
                mins = mathutils.Vector(map(min, mins, p))
                maxs = mathutils.Vector(map(max, maxs, p))
    centre = (mins + maxs) / 2
    size = (maxs - mins).length
    cam_data = bpy.data.cameras.new("probe_camera")
    cam = bpy.data.objects.new("probe_camera", cam_data)
    scene.collection.objects.link(cam)
    if opts.get("--view", ["oblique"])[0] == "top":  # straight down Blender's -Z (glTF's -Y), +X to the right
        cam.location = centre + mathutils.Vector((0, 0, 1.2 * size))
    else:
        cam.location = centre + mathutils.Vector((0.35 * size, -0.45 * size, 0.9 * size))
    cam.rotation_euler = (centre - cam.location).to_track_quat("-Z", "Y").to_euler()
    scene.camera = cam
    sun = bpy.data.objects.new("probe_sun", bpy.data.lights.new("probe_sun", "SUN"))
    sun.data.energy = 4.0
    sun.rotation_euler = (0.5, 0.3, 0.0)
    scene.collection.objects.link(sun)
    world = bpy.data.worlds.new("probe_world")
    world.color = (0.04, 0.045, 0.05)
    scene.world = world
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 16
    scene.cycles.device = "CPU"
    scene.cycles.use_denoising = False
    scene.render.resolution_x = 480
    scene.render.resolution_y = 360
    scene.render.filepath = out
    bpy.ops.render.render(write_still=True)
    print("  rendered frame %d to %s" % (frame, out))
print("ALL CHECKS PASSED")
