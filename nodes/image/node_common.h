#pragma once
// Helpers shared by the image family's node adapters (not used by the kernels).
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "image/edge.h"
#include "texgraph/image.h"
#include "texgraph/node.h"

namespace texgraph::imaging::nodes {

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

inline Edge edge_param(const ParamView& p, const std::string& name = "edge") {
  Edge e;
  if (!parse_edge(p.get_string(name), e))
    throw NodeError(name, "unknown edge mode '" + p.get_string(name) + "'");
  return e;
}

inline std::pair<int, int> resolution_param(const ComputeContext& ctx, const std::string& name,
                                            int64_t channels) {
  const auto [w, h] = ctx.params().get_int_pair(name);
  if (w < 1 || h < 1) throw NodeError(name, "resolution must be at least [1, 1]");
  ctx.check_image_size(name, w, h, channels);
  return {int(w), int(h)};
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

inline const std::vector<std::string>& edge_choices() {
  static const std::vector<std::string> c = {"clamp", "zero", "mirror", "wrap"};
  return c;
}

}  // namespace texgraph::imaging::nodes
