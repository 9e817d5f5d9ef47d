// proximity.filter: closest points on the scratchee within the threshold, as contacts in its UV
// space (thin adapter over contact_extract.h, where side, weights and strokes are documented).
#include "proximity/contact_extract.h"
#include "proximity/contact_warnings.h"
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
  s.type = "proximity.filter";
  s.version = 4;  // 4: min_speed, threshold with a unit; contacts as a stream
  s.doc =
      "For every sampled scratcher point at every sampled time, the closest point on the scratchee's surface "
      "(Embree BVH, queries bounded by the threshold); kept when its distance is within the threshold "
      "(inclusive), with its UV on the scratchee's UV set, 3D point, triangle, signed distance, depth "
      "(threshold - distance), Archard-style wear (depth x tangential sliding distance since the previous "
      "sample), sliding direction in UV space and the link to the same point's previous contact on the same "
      "UV "
      "island. side 'outer' ignores points on the far side of the surface they are closest to (beyond the "
      "penetration tolerance); 'both' is the thesis' behaviour. Also outputs the scratchee's UV layout.";
  s.inputs = {port("samples", "samples", "animation.sample's scratcher points and scratchee surface")};
  s.outputs = {port("contacts", "contacts", "kept contacts, ordered by time, pair, scratcher point"),
               port("layout", "uvlayout", "the scratchee's UVs, triangles and UV island ids")};
  ParamSpec threshold = param("threshold", ParamType::Json, 1.5,
                              "max scratcher-to-surface distance: scene units, or a length with a unit "
                              "(\"2mm\", \"0.5cm\") in the unit the scene file declares");
  ParamSpec side =
      param("side", ParamType::Enum, "outer",
            "'outer': only points on the outer side of the surface they are closest to, or inside it by at "
            "most 'penetration' (distance is then negative); 'both': either side (the thesis)");
  side.choices = {"outer", "both"};
  ParamSpec normal = param("normal", ParamType::Enum, "geometric",
                           "which normal decides the side: the triangle's ('geometric', by winding) or the "
                           "interpolated vertex normal ('shading')");
  normal.choices = {"geometric", "shading"};
  ParamSpec penetration =
      param("penetration", ParamType::Float, -1.0,
            "side 'outer': how far inside the surface a point may be and still count, scene units; "
            "negative means half the threshold");
  ParamSpec min_speed =
      param("min_speed", ParamType::Float, -1.0,
            "relative sliding speed (scene units per second) below which a contact is not a "
            "scratch; 0 keeps every contact (the thesis); negative: 1% of the threshold per "
            "second, which drops parts moving rigidly together");
  s.params = {threshold, side, normal, penetration, min_speed};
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
  proximity::ProximitySettings cfg;
  const double threshold = proximity::threshold_in_scene_units(p.raw("threshold"), *samples);
  cfg.threshold = float(threshold);
  cfg.min_speed = proximity::effective_min_speed(p.get_float("min_speed"), threshold);
  cfg.side = p.get_string("side") == "both" ? proximity::Side::Both : proximity::Side::Outer;
  cfg.normal = p.get_string("normal") == "shading" ? proximity::NormalSource::Shading
                                                   : proximity::NormalSource::Geometric;
  cfg.penetration = float(p.get_float("penetration"));
  cfg.memory_budget = ctx.memory_budget();
  // Checked and prepared here; the contacts are computed as consumers stream (histogram) or read them.
  auto result = proximity::filter_contact_stream(samples, cfg);
  for (const auto& w : proximity::setup_warnings(*samples, threshold, true)) ctx.warn(w);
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
