#include "heat_legend.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "image/colormap.h"

namespace graphrun {

namespace {

constexpr int kStops = 17;

// The colormap node whose output the heat-map writer writes, else the first colormap node.
const texgraph::ResolvedNode* heat_colormap_node(const texgraph::ResolvedGraph& g) {
  for (auto& id : g.topo_order) {
    auto& n = g.nodes.at(id);
    if (n.type->spec.type != "image.write" || !n.params.contains("path")) continue;
    if (std::filesystem::path(n.params["path"].get<std::string>()).stem() != "heatmap") continue;
    for (auto& [port, srcs] : n.inputs)
      for (auto& s : srcs)
        if (auto it = g.nodes.find(s.node); it != g.nodes.end() && it->second.type->spec.type == "colormap")
          return &it->second;
  }
  for (auto& id : g.topo_order)
    if (g.nodes.at(id).type->spec.type == "colormap") return &g.nodes.at(id);
  return nullptr;
}

template <class T>
T param_or(const texgraph::ParamValue& params, const char* key, T fallback) {
  return params.contains(key) ? params[key].get<T>() : fallback;
}

}  // namespace

texgraph::json heat_legend(const texgraph::ResolvedGraph& graph, const texgraph::EvalResult& result) {
  namespace im = texgraph::imaging;
  const texgraph::ResolvedNode* node = heat_colormap_node(graph);
  if (!node) return nullptr;
  std::shared_ptr<const texgraph::Image> input;
  for (auto& [port, srcs] : node->inputs)
    if (port == "image" && !srcs.empty())
      input = std::dynamic_pointer_cast<const texgraph::Image>(
          result.value(srcs.front().node, srcs.front().port));
  if (!input) return nullptr;
  const std::string map_name = param_or<std::string>(node->params, "map", "thesis");
  const std::string mode_name = param_or<std::string>(node->params, "normalize", "max");
  const im::ColormapName* map = texgraph::find_choice(im::kColormaps, map_name);
  const im::Normalize* mode = texgraph::find_choice(im::kNormalizations, mode_name);
  if (!map || !mode) return nullptr;
  const double percentile = param_or<double>(node->params, "percentile", 99.5);
  std::vector<const texgraph::ImageBuffer*> tiles;
  for (auto& t : input->tiles) tiles.push_back(&t.buffer);
  const double norm =
      im::normalization(tiles, *mode, percentile, param_or<double>(node->params, "value", 1.0));
  texgraph::json stops = texgraph::json::array();
  for (int i = 0; i < kStops; ++i) {
    const auto c = im::colormap_display(*map, float(i) / float(kStops - 1));
    auto byte = [](float v) { return int(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
    stops.push_back(fmt::format("#{:02x}{:02x}{:02x}", byte(c[0]), byte(c[1]), byte(c[2])));
  }
  return {{"node", node->id},         {"map", map_name}, {"normalize", mode_name},
          {"percentile", percentile}, {"norm", norm},    {"stops", stops}};
}

}  // namespace graphrun
