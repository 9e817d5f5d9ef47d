// report.hotspots: a JSON report of the hottest regions of a wear map (thesis section 5.2, engineering use).
#include "hotspots.h"
#include "texgraph/json_value.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
// What a contact weighs in the 3D positions: 1 (count), or one of its values.
constexpr Choice<HugePageVector<float> Contacts::*> kWeights[] = {
    {"count", nullptr}, {"depth", &Contacts::depth}, {"wear", &Contacts::wear}};

NodeSpec spec() {
  return {
      .type = "report.hotspots",
      .doc =
          "The hottest regions of a wear or density map as JSON: peak UV and texel, 3D position on the part, "
          "share of the total. Peaks are picked greedily; each claims the texels within `radius` of it.",
      .inputs = {{.name = "image",
                  .type = "image",
                  .doc = "wear or density map (first channel, UDIM tile 1001)"},
                 {.name = "contacts",
                  .type = "contacts",
                  .doc = "the contacts the map was made from (for 3D positions)"}},
      .outputs =
          {{.name = "report",
            .type = "json",
            .doc = "{\"total\", \"hotspots\": [{\"uv\", \"texel\", \"position\", \"share\", \"peak\"}]}"}},
      .params = {{.name = "count",
                  .type = ParamType::Int,
                  .default_value = 5,
                  .doc = "number of regions",
                  .min = 1.0,
                  .max = 1000.0},
                 {.name = "radius",
                  .type = ParamType::Float,
                  .default_value = 0.05,
                  .doc = "region radius, fraction of the map width",
                  .min = 0.001,
                  .max = 0.5},
                 {.name = "weight",
                  .type = ParamType::Enum,
                  .default_value = "wear",
                  .doc = "per-contact weight for 3D positions",
                  .choices = choice_names(kWeights)}},
  };
}

void compute(ComputeContext& ctx) {
  auto img = ctx.input_as<Image>("image");
  auto contacts = ctx.input_as<Contacts>("contacts");
  if (!img || img->tiles.empty()) throw NodeError("image", "no image");
  const ImageBuffer& map = img->first();
  HotspotOptions opt;
  opt.count = int(ctx.params().get_int("count"));
  opt.radius = ctx.params().get_float("radius");
  std::span<const float> w;  // empty: every contact counts once
  if (const auto weight = ctx.params().get_enum("weight", kWeights)) w = (*contacts).*weight;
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
