"""Embedding texgraph in Python (a DCC script, a pipeline tool): the same steps as embed_scratch_map.cpp.

    PYTHONPATH=<prefix>/lib/python3.11/dist-packages python3 example.py

Inside Blender (Debian's blender runs on the system Python 3.11):
    blender -b --python example.py      (with that folder on PYTHONPATH or sys.path)
"""
import json
import logging

import numpy as np

import texgraph

logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
log = logging.getLogger("texgraph")
LEVELS = {"debug": logging.DEBUG, "info": logging.INFO, "warning": logging.WARNING, "error": logging.ERROR}

# 1. texgraph's messages into Python's logging.
texgraph.set_log_callback(lambda level, message: log.log(LEVELS[level], message))


# 2. A node type defined in Python. compute(ctx) runs with the GIL held; images arrive as
#    read-only float32 arrays (height, width, channels), row 0 at the top.
def coverage(ctx):
    density = ctx.input("image").pixels[..., 0]
    ctx.set_output("share", float(np.mean(density > ctx.param("level"))))


texgraph.register_node_type(
    "host.coverage", coverage,
    inputs=[("image", "image", "a density or count map")],
    outputs=[("share", "number", "fraction of texels above level")],
    params=[{"name": "level", "type": "float", "default": 0.0, "min": 0.0, "doc": "texels above count"}],
    doc="Share of the texels of channel 0 above `level`.")

# 3. A graph that uses it, evaluated in memory.
graph = texgraph.Graph.load_string(json.dumps({
    "texgraph": 1,
    "parameters": {"threshold": {"default": 1.5, "bind": ["contacts.threshold"], "min": 0}},
    "nodes": {
        "scene": {"type": "scene.load", "params": {"source": "builtin:pendulum"}},
        "sample": {"type": "animation.sample", "inputs": {"scene": "scene"}, "params": {"frames": [1, 64]}},
        "contacts": {"type": "proximity.filter", "inputs": {"samples": "sample"}},
        "hist": {"type": "histogram", "inputs": {"contacts": "contacts.contacts"}, "params": {"resolution": [128, 128]}},
        "smooth": {"type": "filter.box", "inputs": {"image": "hist.image"}, "params": {"radius": 2}},
        "covered": {"type": "host.coverage", "inputs": {"image": "smooth"}},
    },
    "outputs": ["smooth", "covered"],
}), name="example.json")
evaluator = texgraph.Evaluator(use_disk=False)  # keep it: it holds the cache
cancel = texgraph.CancelToken()                 # cancel.cancel() from a UI callback or another thread


def report(title, result):
    density = result["smooth"].pixels
    print(f"{title}: computed {result.computed}; peak density {density.max():.2f}, "
          f"{100 * result['covered']:.1f}% scratched")


try:
    report("first evaluation", evaluator.evaluate(graph, cancel=cancel, progress=lambda node, f: None))
    # 4. After a change only what it reaches recomputes (scene and sampling are cache hits).
    graph.set("threshold", 0.75)
    report("after threshold = 0.75", evaluator.evaluate(graph, cancel=cancel))
except texgraph.GraphError as e:  # invalid graph or value; e.diagnostics has the details
    raise SystemExit(f"invalid graph:\n{e}")
except texgraph.ComputeError as e:  # e.node names the failing node
    raise SystemExit(str(e))
finally:
    texgraph.set_log_callback(None)
