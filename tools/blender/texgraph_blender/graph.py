"""The graph a bake evaluates: a shipped or user graph file, adapted to the panel's settings (texel or
surface mode, a roughness map), pointed at the host scene, with its image.write nodes as the outputs."""
import json
import os

import bpy

SHIPPED = {("TEXELS", False): "scratch_texels.json", ("SURFACE", False): "scratch_default.json",
           ("TEXELS", True): "scratch_directional.json", ("SURFACE", True): "scratch_directional.json"}


class Output:
    def __init__(self, name, write_node, source):
        self.name = name              # file stem: "albedo", "normal", ...
        self.write_node = write_node  # the image.write node that saves it
        self.source = source          # the node (or node.port) that computes it


def graph_path(tg, settings):
    if settings.graph:
        p = bpy.path.abspath(settings.graph)
        if os.path.isfile(p):
            return p
        return str(tg.find_graph_file(settings.graph))  # a bare shipped name
    return str(tg.find_graph_file(SHIPPED[(settings.mode, settings.look == "DIRECTIONAL")]))


def _adapt(doc, mode, resolution_param):
    """Switches proximity nodes to the mode and adds a roughness map when the graph has none."""
    nodes = doc["nodes"]
    want, other = ("proximity.texels", "proximity.filter") if mode == "TEXELS" else ("proximity.filter",
                                                                                     "proximity.texels")
    for nid, n in nodes.items():
        if n.get("type") == other:
            n["type"] = want
            n["params"] = {k: v for k, v in n.get("params", {}).items() if k in ("threshold", "min_speed")}
            bind = resolution_param.setdefault("bind", []) if resolution_param is not None else None
            if bind is not None:
                key = f"{nid}.resolution"
                if want == "proximity.texels" and key not in bind:
                    bind.append(key)
                if want == "proximity.filter" and key in bind:
                    bind.remove(key)
    if mode == "SURFACE":
        for n in nodes.values():
            if n.get("type") == "animation.sample":
                n.setdefault("params", {})["sampling"] = "surface"
    if not any(n.get("type") == "roughness.from_mask" for n in nodes.values()) and "heat" in nodes:
        nodes["texgraph_roughness"] = {"type": "roughness.from_mask", "inputs": {"mask": "heat"}}
        nodes["write_roughness"] = {"type": "image.write", "inputs": {"image": "texgraph_roughness.roughness"},
                                    "params": {"path": "roughness.png"}}
        if "outputs" in doc:
            doc["outputs"].append("write_roughness")


def surface_density(threshold, area, max_points=2_000_000):
    """Surface-sampling points per square unit: about two per threshold along the surface, so strokes
    have no gaps, bounded so the scratchers carry at most max_points."""
    d = 4.0 / max(threshold, 1e-9) ** 2
    return min(d, max_points / area) if area > 0 else d


def build(tg, settings, scene_name, scratchers, scratchee, uv_map, frames, base_path, scratcher_area=0.0):
    path = graph_path(tg, settings)
    with open(path) as f:
        doc = json.load(f)
    params = doc.get("parameters", {})
    _adapt(doc, settings.mode, params.get("resolution"))
    if "parameters" in doc and settings.mode == "SURFACE" and "sampling" in params:
        params["sampling"]["default"] = "surface"
    g = tg.Graph.load_string(json.dumps(doc), base_dir=os.path.dirname(path), name=path)
    nodes = g.nodes
    for nid, n in nodes.items():
        if n["type"] == "scene.load":
            g.set(f"{nid}.source", f"host:{scene_name}")
        elif n["type"] == "animation.sample":
            g.set(f"{nid}.scratcher", list(scratchers))
            g.set(f"{nid}.scratchee", scratchee)
            g.set(f"{nid}.frames", list(frames))
            g.set(f"{nid}.uv_set", uv_map)
            if "pairs" in n["params"]:
                g.set(f"{nid}.pairs", [])
            if settings.mode == "SURFACE":
                g.set(f"{nid}.density", max(float(n["params"].get("density", 16.0)),
                                            surface_density(settings.threshold, scratcher_area)))
        elif n["type"] in ("proximity.filter", "proximity.texels"):
            g.set(f"{nid}.threshold", settings.threshold)
    gp = g.parameters
    for name, value in (("threshold", settings.threshold), ("resolution", [settings.resolution] * 2),
                        ("padding", settings.padding)):
        if name in gp:
            g.set(name, value)
    if base_path and "base" in gp:
        g.set("base", base_path)
    if settings.look == "IMAGE" and settings.scratch_image and "scratches" in gp:
        g.set("scratches", bpy.path.abspath(settings.scratch_image))
    outputs = []
    for nid, n in g.nodes.items():
        if n["type"] == "image.write" and "image" in n["inputs"]:
            stem = os.path.splitext(os.path.basename(str(n["params"].get("path", nid))))[0]
            outputs.append(Output(stem, nid, n["inputs"]["image"][0]))
    return g, outputs


def needed(g, outputs):
    """The nodes evaluating `outputs` (node ids) computes: they and everything they read from."""
    nodes, seen, todo = g.nodes, set(), list(outputs)
    while todo:
        nid = todo.pop()
        if nid in seen or nid not in nodes:
            continue
        seen.add(nid)
        for refs in nodes[nid].get("inputs", {}).values():
            todo.extend(r.partition(".")[0] for r in refs)
    return seen
