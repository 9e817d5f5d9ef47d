"""Baked files become Blender images named <scratchee>_<output>. The files are read back by Blender
itself, so orientation (Blender's row 0 is the bottom, the files' the top) is Blender's own reading;
colour maps are sRGB, data maps (counts, density, height, normal, roughness) Non-Color."""
import os

import bpy
import numpy as np


def image_name(scratchee, output):
    return f"{scratchee}_{output}"


def load(name, path, color):
    img = bpy.data.images.get(name)
    stored = bpy.path.relpath(path) if bpy.data.filepath else path
    if img is None:
        img = bpy.data.images.load(path)
        img.name = name
    img.filepath = stored
    img.source = "FILE"
    img.reload()
    img.colorspace_settings.name = "sRGB" if color else "Non-Color"
    img.alpha_mode = "STRAIGHT"
    return img


def linear_to_srgb(x):
    x = np.clip(x, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def solid_base(path, rgba_linear, resolution):
    """A base colour texture of one colour, for materials whose Base Color is a value."""
    name = "texgraph_base_colour"
    img = bpy.data.images.get(name) or bpy.data.images.new(name, resolution, resolution, alpha=False)
    if tuple(img.size) != (resolution, resolution):
        img.scale(resolution, resolution)
    rgb = linear_to_srgb(np.array(rgba_linear[:3], np.float32))
    px = np.empty((resolution * resolution, 4), np.float32)
    px[:, :3] = rgb
    px[:, 3] = 1.0
    img.pixels.foreach_set(px.reshape(-1))
    img.filepath_raw = path
    img.file_format = "PNG"
    img.save()
    bpy.data.images.remove(img)
    return path


def base_texture(material, out_dir, resolution):
    """The file of the image connected to the material's Base Color, or a solid-colour file."""
    bsdf = principled(material) if material else None
    color = (0.8, 0.8, 0.8, 1.0)
    if bsdf is not None:
        sock = bsdf.inputs["Base Color"]
        src = _original_source(material, sock)
        if src is not None and src.node.type == "TEX_IMAGE" and src.node.image is not None:
            img = src.node.image
            p = bpy.path.abspath(img.filepath, library=img.library)
            if img.packed_file is None and os.path.isfile(p):
                return p
            p = os.path.join(out_dir, "texgraph_base.png")
            copy = img.copy()
            copy.filepath_raw = p
            copy.file_format = "PNG"
            copy.save()
            bpy.data.images.remove(copy)
            return p
        if src is None:
            color = tuple(sock.default_value)
        elif src.node.type == "RGB":
            color = tuple(src.node.outputs[0].default_value)
    return solid_base(os.path.join(out_dir, "texgraph_base.png"), color, resolution)


def principled(material):
    if not material or not material.use_nodes:
        return None
    for n in material.node_tree.nodes:
        if n.type == "BSDF_PRINCIPLED":
            return n
    return None


def _original_source(material, socket):
    """The output socket that fed `socket` before texgraph's nodes were put in between."""
    from . import material as mat

    return mat.original_link(material, socket)
