// image.read: image files through OpenImageIO, or a builtin texture.
#include <sys/stat.h>

#include <memory>
#include <sstream>

#include "image/builtin_textures.h"
#include "image/image_io.h"
#include "image/node_common.h"
#include "texgraph/builtin_source.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "image.read",
      .version = 1,
      .doc =
          "Reads PNG, JPEG, TIFF, EXR (anything OpenImageIO reads). 8/16-bit colour files are sRGB and are "
          "decoded to linear light (unless their oiio:ColorSpace says linear); float/half files (EXR) are "
          "linear; EXR colour with alpha is un-premultiplied. role = auto treats 3-4 channel images as "
          "colour and 1-2 channel images as data. A path containing <UDIM> reads every matching tile file. "
          "Builtin textures, at `resolution`: builtin:painted_metal (procedural painted metal), builtin:blue "
          "(the thesis' plain blue), builtin:procedural (pattern.scratches' default strokes, RGBA).",
      .outputs = {{.name = "image", .type = "image", .doc = "the image"}},
      .params = {{.name = "path",
                  .type = ParamType::InputPath,
                  .default_value = "builtin:painted_metal",
                  .doc = "file to read, or builtin:painted_metal | builtin:blue | builtin:procedural",
                  .is_pattern = is_udim_pattern},
                 {.name = "role",
                  .type = ParamType::Enum,
                  .default_value = "auto",
                  .doc = "auto, color (linear light) or data (numbers as stored)",
                  .choices = choice_names(kRoleChoices)},
                 auto_resolution_spec(
                     "[width, height] of builtin textures (files keep their own, and are said to "
                     "differ from it); \"auto\": builtin textures at 1024x1024, files as they are"),
                 {.name = "channels",
                  .type = ParamType::StringList,
                  .default_value = ParamValue::array(),
                  .doc = "channels to keep, by name (R, A) or index; empty = all"}},
      // <UDIM> paths are not single files: their tiles' sizes and times go into the cache key.
      .hash_extra =
          [](const ParamView& p) {
            const std::string path = p.get_path("path");
            if (!is_udim_pattern(path)) return std::string();
            std::ostringstream key;
            const size_t at = path.find("<UDIM>");
            for (int u = 1001; u <= 1999; ++u) {
              std::string f = path;
              f.replace(at, 6, std::to_string(u));
              struct stat st {};
              if (::stat(f.c_str(), &st) == 0)
                key << u << ':' << st.st_size << ':' << st.st_mtim.tv_sec << '.' << st.st_mtim.tv_nsec << ';';
            }
            return key.str();
          },
      .check_params = check_auto_resolution,
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  const std::string path = p.get_path("path");
  const RoleChoice role = p.get_enum("role", kRoleChoices);
  Image img;
  if (is_builtin(path)) {
    // Checked against --max-memory before drawing: the floats per texel the builtin allocates.
    const std::string name(builtin_name(path));
    const auto [w, h] = auto_resolution_param(ctx, builtin_texture_floats(name), nullptr, kDefaultMapSize);
    img = blame("path", [&] { return builtin_texture(name, w, h); });
    if (role == RoleChoice::Data) img.role = ImageRole::Data;
  } else {
    ReadOptions o;
    o.role = role;
    o.channels = p.get_strings("channels");
    try {
      img = read_image_file(path, o);
    } catch (const std::invalid_argument& e) {
      throw NodeError("channels", e.what());
    } catch (const std::exception& e) {
      throw NodeError("path", e.what());
    }
    for (const ImageTile& t : img.tiles)
      ctx.check_image_size("path", t.buffer.width, t.buffer.height, t.buffer.channels);
    // Maps made at 'resolution' (counts, heat map) and maps made over this image (albedo, normal)
    // would then differ in size, or be stretched when the aspect differs.
    // "auto": the maps follow this image, so there is nothing to compare.
    if (img.tiles.size() == 1 && !resolution_is_auto(p)) {
      const auto [w, h] = p.get_int_pair("resolution");
      const int64_t fw = img.tiles[0].buffer.width, fh = img.tiles[0].buffer.height;
      if (fw != w || fh != h) {
        std::ostringstream m;
        m << "'" << path << "' is " << fw << "x" << fh << " but 'resolution' is [" << w << ", " << h
          << "]: maps made at "
          << "the resolution and maps made over this image will differ in size"
          << (fw * h != fh * w ? ", and its aspect differs, so contacts are stretched over it" : "")
          << "; set resolution to [" << fw << ", " << fh << "] to match";
        ctx.warn(m.str());
      }
    }
  }
  ctx.set_output("image", std::make_shared<Image>(std::move(img)));
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
