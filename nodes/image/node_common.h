#pragma once
// Helpers shared by the image family's node adapters (not used by the kernels).
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "image/edge.h"
#include "image/material_presets.h"
#include "texgraph/image.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {

// The image on `port`, or a NodeError naming the port if it is missing (required) or not an image.
inline std::shared_ptr<const Image> image_input(const ComputeContext& ctx, const std::string& port,
                                                bool required = true) {
  ValuePtr v = ctx.input(port);
  if (!v) {
    if (required) throw NodeError(port, "input '" + port + "' is not connected");
    return nullptr;
  }
  auto img = std::dynamic_pointer_cast<const Image>(v);
  if (!img) throw NodeError(port, "expects an image, got " + v->type_name());
  if (img->tiles.empty()) throw NodeError(port, "image has no tiles");
  return img;
}

// Runs f(), turning a kernel's std::invalid_argument into a NodeError naming `param`.
template <class F>
auto blame(const std::string& param, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw NodeError(param, e.what());
  }
}

inline std::pair<int, int> resolution_param(const ComputeContext& ctx, const std::string& name,
                                            int64_t channels) {
  const auto [w, h] = ctx.params().get_int_pair(name);
  if (w < 1 || h < 1) throw NodeError(name, "resolution must be at least [1, 1]");
  ctx.check_image_size(name, w, h, channels);
  return {int(w), int(h)};
}

// The preset a 'material' param (choices material_choices()) names; null for "custom".
inline const MaterialPreset* material_param(const ParamView& p) {
  const std::string name = p.get_string("material");
  const MaterialPreset* m = find_material_preset(name);
  if (!m && name != "custom") throw NodeError("material", "unknown material '" + name + "'");
  return m;
}

// The size of builtin textures, and of maps when nothing else gives one.
inline constexpr std::pair<int, int> kDefaultMapSize{1024, 1024};

// A 'resolution' param that may also be "auto" (the maps follow another image's size).
inline ParamSpec auto_resolution_spec(const std::string& doc) {
  return {.name = "resolution",
          .type = ParamType::Json,
          .default_value = ParamValue::array({1024, 1024}),
          .doc = doc};
}

inline bool resolution_is_auto(const ParamView& p) {
  const ParamValue& v = p.raw("resolution");
  return v.is_string() && v.get<std::string>() == "auto";
}

// Validation of such a param (NodeSpec::check_params), so a bad value is refused before anything runs.
inline void check_auto_resolution(const ParamView& p) {
  if (resolution_is_auto(p)) return;
  const ParamValue& v = p.raw("resolution");
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
    throw NodeError("resolution", "expected [width, height] (two integers) or \"auto\", got " + v.dump());
  for (const ParamValue& e : v) {
    if (e.get<int64_t>() < 1)
      throw NodeError("resolution", std::to_string(e.get<int64_t>()) + " is below the minimum 1");
    if (e.get<int64_t>() > 65536)
      throw NodeError("resolution", std::to_string(e.get<int64_t>()) + " is above the maximum 65536");
  }
}

// 'resolution' as [width, height], or for "auto" the size of `like`'s first tile, else `fallback`.
inline std::pair<int, int> auto_resolution_param(const ComputeContext& ctx, int64_t channels,
                                                 const Image* like, std::pair<int, int> fallback) {
  if (resolution_is_auto(ctx.params()))
    return like && !like->tiles.empty()
               ? std::pair<int, int>{int(like->tiles[0].buffer.width), int(like->tiles[0].buffer.height)}
               : fallback;
  check_auto_resolution(ctx.params());
  return resolution_param(ctx, "resolution", channels);
}

// The tile of `img` with this udim, or null.
inline const ImageBuffer* find_tile(const Image& img, int udim) {
  for (const ImageTile& t : img.tiles)
    if (t.udim == udim) return &t.buffer;
  return nullptr;
}

inline std::string size_text(const ImageBuffer& b) {
  return std::to_string(b.width) + "x" + std::to_string(b.height);
}

// The 'edge' param of the filters: what lies beyond the border.
inline ParamSpec edge_param_spec(const std::string& doc) {
  return {.name = "edge",
          .type = ParamType::Enum,
          .default_value = "clamp",
          .doc = doc,
          .choices = choice_names(kEdges)};
}

// An image made tile by tile from `in`: f(tile) gives the new tile's buffer, under the same UDIM, in
// the same order; between tiles the compute can be cancelled, and progress counts tiles.
template <class F>
std::shared_ptr<Image> map_tiles(ComputeContext& ctx, const Image& in, ImageRole role, F&& f) {
  auto out = std::make_shared<Image>();
  out->role = role;
  for (size_t i = 0; i < in.tiles.size(); ++i) {
    out->tiles.push_back({in.tiles[i].udim, f(in.tiles[i])});
    ctx.check_cancelled();
    ctx.progress(double(i + 1) / double(in.tiles.size()));
  }
  return out;
}

}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
