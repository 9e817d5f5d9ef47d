"""The scratchee's material gets a node frame "texgraph": the albedo mixed over whatever fed Base
Color (by the heat map's alpha, so untouched texels keep the artist's colour), a Normal Map node, and
roughness mixed over the existing roughness. Nothing the artist made is deleted: what fed the
Principled BSDF's inputs is remembered on the frame, and baking again removes only texgraph's nodes
and wires the remembered sources back in before adding the new ones."""
import bpy

FRAME = "texgraph"
PREFIX = "texgraph."
SOCKETS = ("Base Color", "Normal", "Roughness")


def _frame(material):
    return material.node_tree.nodes.get(FRAME) if material and material.use_nodes else None


def _ours(node):
    return node.name == FRAME or node.name.startswith(PREFIX)


def original_link(material, socket):
    """The output socket that feeds `socket`, looking through texgraph's nodes to what fed it before."""
    if not socket.is_linked:
        return None
    src = socket.links[0].from_socket
    if not _ours(src.node):
        return src
    frame = _frame(material)
    record = dict(frame.get("texgraph_sources", {})) if frame else {}
    entry = record.get(socket.name, "")
    if not entry:
        return None
    node_name, identifier = entry.split("\t")
    node = material.node_tree.nodes.get(node_name)
    if node is None:
        return None
    return next((o for o in node.outputs if o.identifier == identifier), None)


def remove(material):
    """Removes texgraph's nodes and wires the remembered sources back; returns them (socket -> source)."""
    from .images import principled

    nt = material.node_tree
    bsdf = principled(material)
    sources = {name: original_link(material, bsdf.inputs[name]) for name in SOCKETS} if bsdf else {}
    for n in [n for n in nt.nodes if _ours(n)]:
        nt.nodes.remove(n)
    for name, src in sources.items():
        if src is not None:
            nt.links.new(src, bsdf.inputs[name])
    return sources


def ensure_material(obj):
    if obj.active_material is None:
        m = bpy.data.materials.new(f"{obj.name}_material")
        m.use_nodes = True
        obj.data.materials.append(m)
    m = obj.active_material
    if not m.use_nodes:
        m.use_nodes = True
    return m


def apply(material, uv_map, images):
    """images: output name -> bpy image (albedo, heatmap, normal, roughness used when present)."""
    from .images import principled

    nt = material.node_tree
    bsdf = principled(material)
    if bsdf is None:
        bsdf = nt.nodes.new("ShaderNodeBsdfPrincipled")
        out = next((n for n in nt.nodes if n.type == "OUTPUT_MATERIAL"), None) or nt.nodes.new(
            "ShaderNodeOutputMaterial")
        nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    sources = remove(material)
    frame = nt.nodes.new("NodeFrame")
    frame.name = frame.label = FRAME
    frame["texgraph_sources"] = {k: (f"{v.node.name}\t{v.identifier}" if v is not None else "")
                                 for k, v in sources.items()}
    x0, y0 = bsdf.location.x - 900, bsdf.location.y

    def node(kind, name, x, y):
        n = nt.nodes.new(kind)
        n.name = n.label = PREFIX + name
        n.location = (x0 + x, y0 + y)
        n.parent = frame
        return n

    uv = node("ShaderNodeUVMap", "uv", 0, -200)
    uv.uv_map = uv_map

    def tex(name, y):
        t = node("ShaderNodeTexImage", name, 200, y)
        t.image = images[name]
        t.interpolation = "Closest" if name in ("counts",) else "Linear"
        nt.links.new(uv.outputs["UV"], t.inputs["Vector"])
        return t

    mask = tex("heatmap", 0) if "heatmap" in images else None
    if "albedo" in images:
        t = tex("albedo", 300)
        mix = node("ShaderNodeMixRGB", "base_color", 550, 300)
        mix.blend_type = "MIX"
        src = sources.get("Base Color")
        if src is not None:
            nt.links.new(src, mix.inputs["Color1"])
        else:
            mix.inputs["Color1"].default_value = bsdf.inputs["Base Color"].default_value
        nt.links.new(t.outputs["Color"], mix.inputs["Color2"])
        if mask is not None:
            nt.links.new(mask.outputs["Alpha"], mix.inputs["Fac"])
        else:
            mix.inputs["Fac"].default_value = 1.0
        nt.links.new(mix.outputs["Color"], bsdf.inputs["Base Color"])
    if "roughness" in images:
        t = tex("roughness", -300)
        mix = node("ShaderNodeMixRGB", "roughness_mix", 550, -300)
        src = sources.get("Roughness")
        if src is not None:
            nt.links.new(src, mix.inputs["Color1"])
        else:
            r = bsdf.inputs["Roughness"].default_value
            mix.inputs["Color1"].default_value = (r, r, r, 1.0)
        nt.links.new(t.outputs["Color"], mix.inputs["Color2"])
        if mask is not None:
            nt.links.new(mask.outputs["Alpha"], mix.inputs["Fac"])
        nt.links.new(mix.outputs["Color"], bsdf.inputs["Roughness"])
    if "normal" in images:
        t = tex("normal", -600)
        nm = node("ShaderNodeNormalMap", "normal_map", 550, -600)
        nm.space = "TANGENT"
        nm.uv_map = uv_map
        nt.links.new(t.outputs["Color"], nm.inputs["Color"])
        nt.links.new(nm.outputs["Normal"], bsdf.inputs["Normal"])
    return frame
