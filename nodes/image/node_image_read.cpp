// image.read: image files through OpenImageIO, or a builtin texture.
#include <sys/stat.h>

#include <memory>
#include <sstream>

#include "image/builtin_textures.h"
#include "image/image_io.h"
#include "image/node_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "image.read";
  s.version = 1;
  s.doc =
      "Reads PNG, JPEG, TIFF, EXR (anything OpenImageIO reads). 8/16-bit colour files are sRGB and are "
      "decoded "
      "to linear light (unless their oiio:ColorSpace says linear); float/half files (EXR) are linear; EXR "
      "colour with alpha is un-premultiplied. role = auto treats 3-4 channel images as colour and 1-2 "
      "channel "
      "images as data. A path containing <UDIM> reads every matching tile file. Builtin textures, at "
      "`resolution`: builtin:painted_metal (procedural painted metal), builtin:blue (the thesis' plain "
      "blue), builtin:procedural (pattern.scratches' default strokes, RGBA).";
  s.outputs = {{"image", "image", "the image"}};
  s.params = {
      {"path", ParamType::InputPath, "builtin:painted_metal",
       "file to read, or builtin:painted_metal | builtin:blue | builtin:procedural"},
      {"role",
       ParamType::Enum,
       "auto",
       "auto, color (linear light) or data (numbers as stored)",
       {},
       {},
       {"auto", "color", "data"}},
      auto_resolution_spec("[width, height] of builtin textures (files keep their own, and are said to "
                           "differ from it); \"auto\": builtin textures at 1024x1024, files as they are"),
      {"channels", ParamType::StringList, json::array(),
       "channels to keep, by name (R, A) or index; empty = all"},
  };
  // <UDIM> paths are not single files: their tiles' sizes and times go into the cache key.
  s.hash_extra = [](const ParamView& p) {
    const std::string path = p.get_path("path");
    if (path.find("<UDIM>") == std::string::npos) return std::string();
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
  };
  s.check_params = check_auto_resolution;
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  const std::string path = p.get_path("path");
  const std::string role = p.get_string("role");
  Image img;
  if (path.rfind("builtin:", 0) == 0) {
    const auto [w, h] = auto_resolution_param(ctx, 4, nullptr, kDefaultMapSize);
    img = blame("path", [&] { return builtin_texture(path.substr(8), w, h); });
    if (role == "data") img.role = ImageRole::Data;
  } else {
    ReadOptions o;
    o.role = role == "color" ? RoleChoice::Color : role == "data" ? RoleChoice::Data : RoleChoice::Auto;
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
