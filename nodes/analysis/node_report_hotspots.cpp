// report.hotspots: a JSON report of the hottest regions of a wear map (thesis section 5.2, engineering use).
#include "hotspots.h"
#include "texgraph/json_value.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "report.hotspots";
  s.doc =
      "The hottest regions of a wear or density map as JSON: peak UV and texel, 3D position on the part, "
      "share of the total. Peaks are picked greedily; each claims the texels within `radius` of it.";
  s.inputs = {{"image", "image", "wear or density map (first channel, UDIM tile 1001)"},
              {"contacts", "contacts", "the contacts the map was made from (for 3D positions)"}};
  s.outputs = {{"report", "json",
                "{\"total\", \"hotspots\": [{\"uv\", \"texel\", \"position\", \"share\", \"peak\"}]}"}};
  s.params = {{"count", ParamType::Int, 5, "number of regions", 1.0, 1000.0},
              {"radius", ParamType::Float, 0.05, "region radius, fraction of the map width", 0.001, 0.5},
              {"weight",
               ParamType::Enum,
               "wear",
               "per-contact weight for 3D positions",
               {},
               {},
               {"count", "depth", "wear"}}};
  return s;
}

void compute(ComputeContext& ctx) {
  auto img = ctx.input_as<Image>("image");
  auto contacts = ctx.input_as<Contacts>("contacts");
  if (!img || img->tiles.empty()) throw NodeError("image", "no image");
  const ImageBuffer& map = img->first();
  HotspotOptions opt;
  opt.count = int(ctx.params().get_int("count"));
  opt.radius = ctx.params().get_float("radius");
  std::string weight = ctx.params().get_string("weight");
  std::span<const float> w;  // empty: every contact counts once
  if (weight == "wear") w = contacts->wear;
  if (weight == "depth") w = contacts->depth;
  auto spots = find_hotspots(map, *contacts, w, opt);
  double total = 0;
  for (float v : map.pixels) total += std::max(0.f, v);
  json doc = {{"map", {{"width", map.width}, {"height", map.height}}},
              {"total", total},
              {"contacts", contacts->size()},
              {"hotspots", json::array()}};
  for (auto& h : spots)
    doc["hotspots"].push_back({{"uv", {h.uv.x, h.uv.y}},
                               {"texel", {h.x, h.y}},
                               {"position", {h.position.x, h.position.y, h.position.z}},
                               {"share", h.share},
                               {"peak", h.peak},
                               {"contacts", h.contacts}});
  ctx.set_output("report", std::make_shared<JsonValue>(std::move(doc)));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
