"""A bake: resolve the parts, check them, read the animation (or reuse the last reading), evaluate the
graph, and put the maps on the material. One texgraph Evaluator is kept per .blend, so a change of
look only (padding, scratch pattern, graph after the contacts) re-runs only what it reaches.

The stages are separate methods so the operator can run them synchronously (background mode, scripts)
or spread over a modal timer and a worker thread (the UI)."""
import os
import time

import bpy
import numpy as np
from bpy.app.handlers import persistent

from . import animation, checks, graph, images, material, runtime


class BakeError(RuntimeError):
    pass


# Edits that can change what the depsgraph evaluates for the parts. Image, material and scene-setting
# edits (including texgraph's own) do not invalidate the reading.
_ANIMATED_TYPES = (bpy.types.Object, bpy.types.Mesh, bpy.types.Armature, bpy.types.Action, bpy.types.Key,
                   bpy.types.Curve, bpy.types.Lattice, bpy.types.Collection, bpy.types.NodeTree)
_edits = 0
_reading = False


@persistent
def _on_depsgraph_update(scene, depsgraph):
    global _edits
    if _reading:
        return
    for u in depsgraph.updates:
        if isinstance(u.id, _ANIMATED_TYPES) and not (isinstance(u.id, bpy.types.NodeTree)
                                                      and u.id.type == "SHADER"):
            _edits += 1
            return


class Session:
    """Per .blend: the Evaluator (its cache) and the last animation read."""

    def __init__(self, tg):
        self.evaluator = tg.Evaluator(use_disk=False)
        self.reading_key = None
        self.reader = None


_sessions = {}
last_job = None  # the last bake that finished, for scripts and tests (timings, what was computed)


def session(tg):
    key = bpy.data.filepath or "<unsaved>"
    if key not in _sessions:
        _sessions[key] = Session(tg)
    return _sessions[key]


def scene_name():
    return "blender:" + (bpy.data.filepath or "<unsaved>")


def resolve_parts(context, settings):
    scratchee = settings.scratchee or context.active_object
    if settings.scratcher_collection is not None:
        scratchers = [o for o in settings.scratcher_collection.all_objects if o.type == "MESH"]
    elif settings.scratcher is not None:
        scratchers = [settings.scratcher]
    else:
        scratchers = [o for o in context.selected_objects if o != scratchee]
    return scratchers, scratchee


def frame_range(context, settings):
    if settings.use_scene_frames:
        return context.scene.frame_start, context.scene.frame_end
    return settings.frame_start, settings.frame_end


def output_dir(settings):
    d = settings.output_dir or "//textures/scratch/"
    if d.startswith("//") and not bpy.data.filepath:
        d = os.path.join(bpy.app.tempdir or "/tmp", "texgraph", d[2:])
    return os.path.normpath(bpy.path.abspath(d))


class BakeJob:
    def __init__(self, context):
        self.tg = runtime.texgraph()
        self.context = context
        self.settings = s = context.scene.texgraph
        self.scratchers, self.scratchee = resolve_parts(context, s)
        self.frames = frame_range(context, s)
        obj = self.scratchee
        self.uv_map = s.uv_map or (next((u.name for u in obj.data.uv_layers if u.active_render), "")
                                   if obj is not None and obj.type == "MESH" else "")
        if obj is not None and obj.type == "MESH" and not self.uv_map and obj.data.uv_layers:
            self.uv_map = obj.data.uv_layers[0].name
        # A generated layout: asked for, or the scratchee has no UV map to bake through.
        self.generate = obj is not None and obj.type == "MESH" and (s.generate_uv or not obj.data.uv_layers)
        problems = checks.check(s, self.scratchers, obj, self.uv_map, self.frames)
        if problems.errors:
            raise BakeError("; ".join(problems.errors))
        self.warnings = list(problems.warnings)
        self.session = session(self.tg)
        names = [o.name for o in self.scratchers] + [obj.name]
        self.key = (tuple(names), self.uv_map, self.generate, self.frames, context.scene.render.fps,
                    context.scene.render.fps_base, _edits)
        self.cached = self.session.reading_key == self.key and self.session.reader is not None
        self.reader = None if self.cached else animation.AnimationReader(
            context, names, {obj.name: [u.name for u in obj.data.uv_layers]}, *self.frames)
        self.cancel = self.tg.CancelToken()
        self.progress = 0.0
        self.result = None
        self.error = None
        self.seconds = {}

    # -- stage 1: main thread -------------------------------------------------------------------------
    def read(self, frames_per_step=None):
        """Reads frames; returns True when the reading is complete."""
        global _reading
        if self.reader is None:
            return True
        t = time.perf_counter()
        _reading = True
        try:
            self.reader.step(frames_per_step or len(self.reader.frames))
        except animation.TopologyChanged as e:
            self.reader.restore_frame()
            raise BakeError(str(e))
        finally:
            _reading = False
        self.seconds["read"] = self.seconds.get("read", 0.0) + time.perf_counter() - t
        self.progress = 0.5 * self.reader.fraction
        if not self.reader.done:
            return False
        _reading = True
        try:
            self.reader.restore_frame()
        finally:
            _reading = False
        return True

    def prepare(self):
        """After reading: registers the host scene and builds the graph (main thread)."""
        t = time.perf_counter()
        s = self.settings
        fps = self.context.scene.render.fps / self.context.scene.render.fps_base
        if self.reader is not None:
            scene = self.reader.scene(self.tg, fps, {} if self.generate else {self.scratchee.name: self.uv_map})
            self.tg.register_scene(scene_name(), scene)
            self.session.reader, self.session.reading_key = self.reader, self.key
        self.out_dir = output_dir(s)
        os.makedirs(self.out_dir, exist_ok=True)
        base = bpy.path.abspath(s.base_color) if s.base_color else images.base_texture(
            self.scratchee.active_material, self.out_dir, s.resolution)
        self.graph, self.outputs = graph.build(self.tg, s, scene_name(), [o.name for o in self.scratchers],
                                               self.scratchee.name, "generate" if self.generate else self.uv_map,
                                               self.frames, base,
                                               self.session.reader.surface_area([o.name for o in self.scratchers]))
        self.seconds["prepare"] = time.perf_counter() - t

    # -- stage 2: any thread --------------------------------------------------------------------------
    def evaluate(self):
        t = time.perf_counter()
        wanted = [o.write_node for o in self.outputs] + sorted({o.source.partition(".")[0] for o in self.outputs})
        if self.generate:
            wanted.append(self.layout_node())

        # The runtime reports each node's own fraction: the bake's is their mean over the nodes the
        # outputs need (a cache hit counts as done when its "finished" event comes).
        needed = graph.needed(self.graph, wanted)
        done = dict.fromkeys(needed, 0.0)
        start = self.progress

        def advance(node, fraction):
            if node in done:
                done[node] = max(done[node], fraction)
                self.progress = start + (1.0 - start) * sum(done.values()) / len(done)

        def on_node(event):
            if event["kind"] == "finished":
                advance(event["node"], 1.0)

        try:
            self.result = self.session.evaluator.evaluate(self.graph, outputs=wanted, out_dir=self.out_dir,
                                                          progress=advance, on_node=on_node, cancel=self.cancel)
        except Exception as e:  # noqa: BLE001 - handed to the main thread
            self.error = e
        self.seconds["evaluate"] = time.perf_counter() - t

    # -- stage 3: main thread -------------------------------------------------------------------------
    def apply(self):
        if self.error is not None:
            if isinstance(self.error, self.tg.Cancelled):
                raise BakeError("cancelled")
            raise BakeError(str(self.error))
        t = time.perf_counter()
        made = {}
        for o in self.outputs:
            files = self.result.value(o.write_node)
            node, _, port = o.source.partition(".")
            value = self.result.value(node, port)
            color = getattr(value, "role", "data") == "color"
            if files:
                made[o.name] = images.load(images.image_name(self.scratchee.name, o.name), files[0], color)
        uv_map = self.uv_map
        if self.generate:
            uv_map = self.add_generated_uv_map()
        mat = material.ensure_material(self.scratchee)
        material.apply(mat, uv_map, made)
        self.images = made
        # The runtime's own warnings (nodes say when a result is probably not what was meant).
        for w in getattr(self.result, "warnings", ()):
            self.warnings.append(f"{w['node']} ({w['type']}): {w['message']}")
        self.contacts = self.contact_count()
        if self.contacts == 0:
            reader = self.session.reader
            d, f = reader.closest_approach([o.name for o in self.scratchers], self.scratchee.name)
            self.warnings.append(f"no contacts: the closest approach was {d:.4g} at frame {f} "
                                 f"(threshold {self.settings.threshold:g})")
        self.seconds["apply"] = time.perf_counter() - t
        self.computed = self.result.computed
        global last_job
        last_job = self

    def layout_node(self):
        """The proximity node whose 'layout' output is the UV layout the maps were made in."""
        for nid, n in self.graph.nodes.items():
            if n["type"] in ("proximity.filter", "proximity.texels"):
                return nid
        raise BakeError("the graph has no proximity node to take the generated UV layout from")

    def add_generated_uv_map(self):
        """Writes the generated layout onto the scratchee's mesh as the UV map 'texgraph' (per face
        corner, from the layout's per-triangle corners) and returns its name."""
        layout = self.result.value(self.layout_node(), "layout")
        tris = self.session.reader.topology[self.scratchee.name][0]  # loop indices per loop triangle
        corner_uv = np.asarray(layout["uv"], np.float32)[np.asarray(layout["triangles"], np.int64)]
        mesh = self.scratchee.data
        loops = len(self.session.reader.topology[self.scratchee.name][1])
        if loops != len(mesh.loops) or corner_uv.shape[0] != tris.shape[0]:
            raise BakeError(f"the modifiers of '{self.scratchee.name}' change its topology ({loops} face corners "
                            f"evaluated, {len(mesh.loops)} in the mesh): apply them, or unwrap it, so the "
                            "generated UV layout can be stored on the mesh")
        loop_uv = np.zeros((len(mesh.loops), 2), np.float32)
        flat = tris.reshape(-1)
        loop_uv[flat] = corner_uv.reshape(-1, 2)
        # A polygon's triangles charted apart give one of its corners two UVs: the last one is kept.
        split = int((np.abs(loop_uv[flat] - corner_uv.reshape(-1, 2)).max(axis=1) > 1e-6).sum())
        if split:
            self.warnings.append(f"{split} face corners of '{self.scratchee.name}' lie on two charts of the "
                                 "generated layout (non-planar faces): triangulate the mesh for exact UVs there")
        layer = mesh.uv_layers.get(checks.GENERATED_UV) or mesh.uv_layers.new(name=checks.GENERATED_UV)
        layer.data.foreach_set("uv", loop_uv.reshape(-1))
        mesh.update()
        self.generated_uv_map = layer.name
        return layer.name

    def contact_count(self):
        for o in self.outputs:
            if o.name == "counts":
                node, _, port = o.source.partition(".")
                return float(self.result.value(node, port).pixels.sum(dtype="float64"))
        return None

    def summary(self):
        t = ", ".join(f"{k} {v:.2f} s" for k, v in self.seconds.items())
        how = "animation reused" if self.cached else f"{len(self.reader.frames)} frames read"
        return f"texgraph: baked {len(self.images)} maps of '{self.scratchee.name}' ({how}; {t})"


def register():
    bpy.app.handlers.depsgraph_update_post.append(_on_depsgraph_update)


def unregister():
    if _on_depsgraph_update in bpy.app.handlers.depsgraph_update_post:
        bpy.app.handlers.depsgraph_update_post.remove(_on_depsgraph_update)
    _sessions.clear()
