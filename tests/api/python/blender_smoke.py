"""Imports the texgraph module inside Blender (blender -b --python-expr) and evaluates a graph in memory.

Exit 77 (ctest: skipped) when blender is not installed. Debian's blender 3.4 runs on the system Python
3.11, the one the module is built for; PYTHONPATH names the built module.
"""
import os
import shutil
import subprocess
import sys

blender = shutil.which("blender")
if not blender:
    print("SKIPPED: blender is not installed (Debian 12: apt-get install --no-install-recommends blender, "
          "49 packages, 81 MB of archives, 267 MB installed)")
    sys.exit(77)

module_dir = os.environ["PYTHONPATH"].split(os.pathsep)[0]
expr = f"""
import sys
sys.path.insert(0, {module_dir!r})
import texgraph, bpy
g = texgraph.Graph.load_string('{{"texgraph": 1, "nodes": {{"g": {{"type": "util.gradient", "params": {{"resolution": [4, 2]}}}}}}}}')
px = texgraph.Evaluator(use_disk=False).evaluate(g)["g"].pixels
assert px.shape == (2, 4, 3) and abs(float(px[1, 2, 0]) - 0.625) < 1e-6, px
print("TEXGRAPH_IN_BLENDER_OK", bpy.app.version_string, sys.version.split()[0])
"""
run = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python-expr", expr],
                     capture_output=True, text=True, timeout=240)
print(run.stdout[-4000:])
print(run.stderr[-4000:], file=sys.stderr)
if run.returncode != 0 or "TEXGRAPH_IN_BLENDER_OK" not in run.stdout:
    sys.exit(1)
