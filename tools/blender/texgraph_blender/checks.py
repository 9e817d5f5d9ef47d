"""Checks before baking: what makes a bake fail or come out probably wrong, said before the wait."""
import math

from mathutils import Vector

GENERATED_UV = "texgraph"  # the UV map a generated layout becomes on the scratchee


class Problems:
    def __init__(self):
        self.errors, self.warnings = [], []

    def error(self, message):
        self.errors.append(message)

    def warn(self, message):
        self.warnings.append(message)


def world_size(obj):
    """Diagonal of the object's bounding box in world space."""
    corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
    lo = Vector([min(c[i] for c in corners) for i in range(3)])
    hi = Vector([max(c[i] for c in corners) for i in range(3)])
    return (hi - lo).length


def suggested_threshold(scratchers, scratchee):
    """1% of the smaller of the scratchers' and the scratchee's sizes: a close brush, not a flood."""
    sizes = [world_size(o) for o in scratchers] + [world_size(scratchee)]
    sizes = [s for s in sizes if s > 0]
    return 0.01 * min(sizes) if sizes else 0.01


def _related(obj, seen):
    """The object and everything that moves it: parents, constraint targets, armatures, drivers."""
    if obj is None or obj in seen:
        return
    seen.add(obj)
    _related(obj.parent, seen)
    for c in getattr(obj, "constraints", ()):
        _related(getattr(c, "target", None), seen)
    for m in getattr(obj, "modifiers", ()):
        _related(getattr(m, "object", None), seen)
    ad = obj.animation_data
    if ad:
        for d in ad.drivers:
            for v in d.driver.variables:
                for t in v.targets:
                    if hasattr(t.id, "animation_data"):
                        _related(t.id if t.id.__class__.__name__ == "Object" else None, seen)


def animation_range(objects):
    """(first, last) keyed frame over every action that moves the objects, or None."""
    seen = set()
    for o in objects:
        _related(o, seen)
    ranges = []
    for o in seen:
        for idb in (o, getattr(o, "data", None), getattr(getattr(o, "data", None), "shape_keys", None)):
            ad = getattr(idb, "animation_data", None) if idb is not None else None
            if ad and ad.action:
                ranges.append(tuple(ad.action.frame_range))
    if not ranges:
        return None
    return min(r[0] for r in ranges), max(r[1] for r in ranges)


def check(settings, scratchers, scratchee, uv_map, frames):
    p = Problems()
    if scratchee is None:
        p.error("no scratchee: pick one, or make the mesh to scratch the active object")
        return p
    if scratchee.type != "MESH":
        p.error(f"the scratchee '{scratchee.name}' is a {scratchee.type.lower()}, not a mesh")
        return p
    if not scratchers:
        p.error("no scratcher: pick one (or a collection), or select it with the scratchee active")
    for o in scratchers:
        if o.type != "MESH":
            p.error(f"the scratcher '{o.name}' is a {o.type.lower()}, not a mesh")
        if o == scratchee:
            p.error(f"'{o.name}' is both the scratcher and the scratchee")
    if not scratchee.data.uv_layers:
        p.warn(f"the scratchee '{scratchee.name}' has no UV map: texgraph generates a UV layout and adds it "
               f"to the mesh as the UV map '{GENERATED_UV}', which the maps are connected through")
    elif settings.generate_uv:
        pass
    elif uv_map and uv_map not in scratchee.data.uv_layers:
        p.error(f"the scratchee '{scratchee.name}' has no UV map '{uv_map}'")
    first, last = frames
    if last < first:
        p.error(f"the frame range {first}-{last} is empty")
    if settings.threshold <= 0:
        p.error("the threshold must be positive")
    if p.errors:
        return p
    r = animation_range(scratchers + [scratchee])
    if r is None:
        p.warn("nothing that moves the scratcher or the scratchee is keyed: the contacts are those of a "
               "single pose repeated")
    elif first < math.floor(r[0]) or last > math.ceil(r[1]):
        p.warn(f"frames {first}-{last} go past the animation (keys at {r[0]:g}-{r[1]:g}): the parts stand "
               "still there and the frames outside count the same contacts again")
    size = world_size(scratchee)
    parts = [world_size(o) for o in scratchers]
    smallest = min(parts + [size])
    if size > 0 and settings.threshold > 0.1 * size:
        p.warn(f"the threshold {settings.threshold:g} is more than a tenth of the scratchee's size "
               f"({size:.3g}): the scratches will be broad bands; "
               f"suggested {suggested_threshold(scratchers, scratchee):.3g}")
    elif smallest > 0 and settings.threshold > 0.5 * smallest:
        p.warn(f"the threshold {settings.threshold:g} is more than half the smallest part's size "
               f"({smallest:.3g}); suggested {suggested_threshold(scratchers, scratchee):.3g}")
    elif size > 0 and settings.threshold < 1e-5 * size:
        p.warn(f"the threshold {settings.threshold:g} is below float precision at the scratchee's size "
               f"({size:.3g}): contacts will be missed")
    for o in scratchers + [scratchee]:
        s = o.matrix_world.to_scale()
        a = [abs(c) for c in s]
        if max(a) > 0 and max(a) - min(a) > 1e-4 * max(a):
            p.warn(f"'{o.name}' has unapplied non-uniform scale ({s.x:.3g}, {s.y:.3g}, {s.z:.3g}): the bake "
                   "is in world space, but tangent-space normal maps and texel density assume uniform "
                   "scale; apply it (Ctrl+A > Scale)")
    return p
