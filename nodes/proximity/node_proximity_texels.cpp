// proximity.texels: every texel of the scratchee's UV layout tested against the scratcher's surface
// at every sampled time (thin adapter over texel_bake.h, which documents culling, side and fields).
#include "proximity/contact_warnings.h"
#include "proximity/texel_bake.h"
#include "scene/length_units.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

ParamSpec param(std::string name, ParamType type, json value, std::string doc) {
  ParamSpec p;
  p.name = std::move(name), p.type = type, p.default_value = std::move(value), p.doc = std::move(doc);
  return p;
}

PortSpec port(std::string name, std::string type, std::string doc) {
  PortSpec p;
  p.name = std::move(name), p.type = std::move(type), p.doc = std::move(doc);
  return p;
}

NodeSpec spec() {
  NodeSpec s;
  s.type = "proximity.texels";
  s.version = 4;  // 4: min_speed, threshold with a unit; contacts as a stream
  s.doc =
      "Texel-space proximity (how Blender's Dynamic Paint bakes): each texel of the scratchee's UV layout "
      "whose "
      "3D point is within the threshold of the scratcher's surface at a sampled time becomes a contact at "
      "the "
      "texel centre's UV, with the same fields as proximity.filter (point_id = texel index, previous = -1). "
      "Only texels near the scratcher are queried. side 'outer' drops texels facing away from the scratcher "
      "unless it is inside the surface by at most 'penetration' without the scratchee in between; 'both' "
      "keeps "
      "either side. Needs a samples value that provides the scratcher's triangles.";
  s.inputs = {port("samples", "samples", "animation.sample's scratcher and scratchee")};
  s.outputs = {port("contacts", "contacts", "one contact per texel and sampled time within the threshold"),
               port("layout", "uvlayout", "the scratchee's UVs, triangles and UV island ids")};
  ParamSpec threshold = param("threshold", ParamType::Json, 1.5,
                              "max texel-to-scratcher distance: scene units, or a length with a unit "
                              "(\"2mm\", \"0.5cm\") in the unit the scene file declares");
  ParamSpec resolution = param("resolution", ParamType::IntPair, json::array({1024, 1024}),
                               "[width, height] of the texel grid per UDIM tile");
  resolution.min = 1;
  resolution.max = 65535;
  ParamSpec side =
      param("side", ParamType::Enum, "outer",
            "'outer': only texels whose surface faces the scratcher (or that it penetrates by at most "
            "'penetration'); 'both': either side");
  side.choices = {"outer", "both"};
  ParamSpec normal =
      param("normal", ParamType::Enum, "geometric",
            "the texel's normal for 'outer': the triangle's ('geometric') or the interpolated vertex "
            "normal ('shading')");
  normal.choices = {"geometric", "shading"};
  ParamSpec penetration =
      param("penetration", ParamType::Float, -1.0,
            "side 'outer': how far inside the surface the scratcher may be and still count, scene "
            "units; negative means half the threshold");
  ParamSpec min_speed =
      param("min_speed", ParamType::Float, -1.0,
            "relative sliding speed (scene units per second) below which a contact is not a "
            "scratch; 0 keeps every contact; negative: 1% of the threshold per second");
  s.params = {threshold, resolution, side, normal, penetration, min_speed};
  // A threshold that is not a length is a graph error (exit 2), found before anything runs.
  s.check_params = [](const ParamView& p) {
    const json& t = p.raw("threshold");
    if (t.is_number() && t.get<double>() < 0)
      throw NodeError("threshold", t.dump() + " is below the minimum 0");
    scene::parse_length(t, "threshold");
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto samples = ctx.input_as<Samples>("samples");
  if (!samples) throw NodeError("the 'samples' input is not a samples value");
  proximity::TexelSettings cfg;
  const double threshold = proximity::threshold_in_scene_units(p.raw("threshold"), *samples);
  cfg.threshold = float(threshold);
  cfg.min_speed = proximity::effective_min_speed(p.get_float("min_speed"), threshold);
  const auto [w, h] = p.get_int_pair("resolution");
  if (w < 1 || h < 1 || w > 65535 || h > 65535)
    throw NodeError("resolution", "must be between 1 and 65535 texels on each side");
  ctx.check_image_size("resolution", w, h, 1);
  cfg.width = int(w), cfg.height = int(h);
  cfg.side = p.get_string("side") == "both" ? proximity::Side::Both : proximity::Side::Outer;
  cfg.normal = p.get_string("normal") == "shading" ? proximity::NormalSource::Shading
                                                   : proximity::NormalSource::Geometric;
  cfg.penetration = float(p.get_float("penetration"));
  cfg.memory_budget = ctx.memory_budget();
  // Checked and rasterized here; the contacts are computed as consumers stream (histogram) or read them.
  auto result = proximity::texel_contact_stream(samples, cfg);
  for (const auto& w : proximity::setup_warnings(*samples, threshold, false)) ctx.warn(w);
  // Whether there are any contacts is known only once they are computed: the consumer says so.
  result.contacts->when_empty = [samples, threshold, min_speed = cfg.min_speed] {
    return proximity::no_contacts_warning(*samples, threshold, min_speed);
  };
  ctx.set_output("contacts", result.contacts);
  ctx.set_output("layout", result.layout);
  ctx.progress(1.0);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
