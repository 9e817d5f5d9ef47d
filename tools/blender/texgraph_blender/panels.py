"""The texgraph panel, in Properties > Object and in the 3D View's sidebar (one draw function)."""
import bpy

from . import runtime


def draw(layout, context):
    s = context.scene.texgraph
    layout.use_property_split = True
    layout.use_property_decorate = False
    if not runtime.available():
        layout.label(text="texgraph module not found", icon="ERROR")
    col = layout.column(align=True)
    col.prop(s, "scratcher")
    col.prop(s, "scratcher_collection", text="or Collection")
    col.prop(s, "scratchee")
    col.operator("texgraph.use_selection", icon="RESTRICT_SELECT_OFF")
    obj = s.scratchee or context.active_object
    if obj is not None and obj.type == "MESH":
        col = layout.column(align=True)
        row = col.row()
        row.enabled = not s.generate_uv and bool(obj.data.uv_layers)
        row.prop_search(s, "uv_map", obj.data, "uv_layers", icon="GROUP_UVS")
        col.prop(s, "generate_uv")
        if not obj.data.uv_layers:
            col.label(text="No UV map: texgraph generates one", icon="INFO")
    col = layout.column(align=True)
    col.prop(s, "use_scene_frames")
    if not s.use_scene_frames:
        row = col.row(align=True)
        row.prop(s, "frame_start")
        row.prop(s, "frame_end")
    row = layout.row(align=True)
    row.prop(s, "threshold")
    row.operator("texgraph.suggest_threshold", text="", icon="DRIVER_DISTANCE")
    layout.row().prop(s, "mode", expand=True)
    layout.prop(s, "look")
    if s.look == "IMAGE":
        layout.prop(s, "scratch_image")
    col = layout.column(align=True)
    col.prop(s, "padding")
    col.prop(s, "resolution")
    layout.prop(s, "base_color")
    layout.prop(s, "output_dir")
    layout.prop(s, "graph")
    if s.status:  # a bake is running
        layout.label(text=s.status, icon="TIME")
        layout.prop(s, "progress", text="", slider=True)
    layout.operator("texgraph.bake", icon="RENDER_STILL")


class TEXGRAPH_PT_object(bpy.types.Panel):
    bl_label = "texgraph Scratches"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "object"

    def draw(self, context):
        draw(self.layout, context)


class TEXGRAPH_PT_sidebar(bpy.types.Panel):
    bl_label = "Scratches"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "texgraph"

    def draw(self, context):
        draw(self.layout, context)


classes = (TEXGRAPH_PT_object, TEXGRAPH_PT_sidebar)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
