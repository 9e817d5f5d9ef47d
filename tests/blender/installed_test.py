"""The installed zip (<prefix>/share/texgraph/blender/texgraph_blender.zip) finds the texgraph module
installed in the same prefix, with nothing on PYTHONPATH (run by run_blender.py)."""
import os
import sys

import bpy

zip_path = os.environ["TEXGRAPH_BLENDER_ZIP"]
prefix = os.environ["TEXGRAPH_PREFIX"]
bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
bpy.ops.preferences.addon_enable(module="texgraph_blender")
from texgraph_blender import runtime  # noqa: E402

tg = runtime.texgraph()
where = os.path.realpath(tg.__file__)
print("texgraph module:", where, tg.__version__)
ok = where.startswith(os.path.realpath(prefix) + os.sep) and hasattr(tg, "register_scene")
print("ok" if ok else "FAIL", "the installed add-on uses the module installed in the prefix")
sys.exit(0 if ok else 1)
