# texgraph for Blender: select the scratcher and the scratchee, bake, and the wear maps are on the
# scratchee's material. The animation is read from Blender's evaluated depsgraph frame by frame and
# handed to the texgraph runtime as arrays; nothing is exported.
bl_info = {
    "name": "texgraph scratch maps",
    "author": "texgraph",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Object > texgraph, and 3D View > Sidebar > texgraph",
    "description": "Bakes scratch and wear maps from the animation: where a moving part passes within a "
                   "threshold of another part's surface",
    "category": "Material",
}

if "bpy" in locals():
    import importlib

    for _m in (runtime, properties, animation, graph, checks, images, material, bake, operators, panels):
        importlib.reload(_m)
else:
    from . import runtime, properties, animation, graph, checks, images, material, bake, operators, panels

import bpy  # noqa: E402

_modules = (properties, operators, panels, bake)


def register():
    for m in _modules:
        m.register()


def unregister():
    for m in reversed(_modules):
        m.unregister()
