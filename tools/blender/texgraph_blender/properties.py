"""Settings stored on the scene (scene.texgraph), so a script or a farm job can drive the bake."""
import bpy
from bpy.props import (BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty,
                       StringProperty)


def _is_mesh(self, obj):
    return obj.type == "MESH"


def _uv_maps(self, context):
    obj = self.scratchee or (context.active_object if context else None)
    if obj is None or obj.type != "MESH" or not obj.data.uv_layers:
        return [("", "(no UV map)", "the scratchee has no UV map")]
    return [(uv.name, uv.name, "") for uv in obj.data.uv_layers]


class TexgraphSettings(bpy.types.PropertyGroup):
    scratcher: PointerProperty(
        name="Scratcher", type=bpy.types.Object,
        description="The object that scratches (empty: the selected objects other than the active one)")
    scratcher_collection: PointerProperty(
        name="Scratcher collection", type=bpy.types.Collection,
        description="Every mesh in this collection scratches (used when set)")
    scratchee: PointerProperty(
        name="Scratchee", type=bpy.types.Object, poll=_is_mesh,
        description="The mesh that gets scratched (empty: the active object)")
    uv_map: StringProperty(
        name="UV Map", default="",
        description="The scratchee's UV map the maps are laid out in (empty: the active render UV map)")
    generate_uv: BoolProperty(
        name="Generate UV Layout", default=False,
        description="Bake through a UV layout texgraph generates (charts cut at sharp edges, flattened, "
                    "packed at one texel density) and add it to the mesh as the UV map 'texgraph', which "
                    "the baked images are connected through. Automatic when the scratchee has no UV map")
    use_scene_frames: BoolProperty(name="Scene frame range", default=True,
                                   description="Bake the scene's frame range")
    frame_start: IntProperty(name="Start", default=1, description="First frame, inclusive")
    frame_end: IntProperty(name="End", default=250, description="Last frame, inclusive")
    threshold: FloatProperty(
        name="Threshold", default=0.02, min=0.0, soft_max=10.0, unit="LENGTH", precision=4,
        description="How close the scratcher must come to the surface, in scene units")
    mode: EnumProperty(
        name="Mode", default="TEXELS",
        items=[("TEXELS", "Texels", "Every texel the scratcher's surface comes within the threshold of "
                "(exact coverage at texel resolution, as Dynamic Paint)"),
               ("SURFACE", "Surface", "Points spread over the scratcher's surface, mapped into "
                "the scratchee's UV space (the thesis' method; counts and stroke directions)")])
    look: EnumProperty(
        name="Scratches", default="RANDOM",
        items=[("RANDOM", "Random", "Procedural scratches in random directions"),
               ("DIRECTIONAL", "Directional", "Scratches that follow the motion"),
               ("IMAGE", "Image", "Scratch imagery from an image file")])
    scratch_image: StringProperty(name="Scratch image", subtype="FILE_PATH", default="")
    padding: FloatProperty(name="Padding", default=0.2, min=0.0, max=1.0,
                           description="Opacity added to the scratches where there is any contact")
    resolution: IntProperty(name="Resolution", default=1024, min=8, max=16384,
                            description="Width and height of the maps, in texels")
    base_color: StringProperty(
        name="Base colour", subtype="FILE_PATH", default="",
        description="Base colour texture (empty: the image connected to the material's Base Color, "
                    "else the Base Color value)")
    output_dir: StringProperty(name="Output folder", subtype="DIR_PATH", default="//textures/scratch/")
    graph: StringProperty(
        name="Graph", subtype="FILE_PATH", default="",
        description="A texgraph graph file or a shipped graph's name (empty: the shipped one for the mode "
                    "and the scratch look)")
    # Progress of a bake running in the background, for the panel.
    progress: FloatProperty(name="Progress", default=0.0, min=0.0, max=1.0, subtype="FACTOR", options={"SKIP_SAVE"})
    status: StringProperty(name="Status", default="", options={"SKIP_SAVE"})


def register():
    bpy.utils.register_class(TexgraphSettings)
    bpy.types.Scene.texgraph = PointerProperty(type=TexgraphSettings)


def unregister():
    del bpy.types.Scene.texgraph
    bpy.utils.unregister_class(TexgraphSettings)
