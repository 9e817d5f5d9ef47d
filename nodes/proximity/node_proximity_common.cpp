#include "proximity/node_proximity_common.h"

#include "proximity/contact_warnings.h"
#include "proximity/node_errors.h"
#include "texgraph/domain/length_units.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

std::vector<ParamSpec> proximity_params(const ProximityParamDocs& docs, std::vector<ParamSpec> extra) {
  std::vector<ParamSpec> params = {
      {.name = "threshold", .type = ParamType::Json, .default_value = 1.5, .doc = docs.threshold}};
  for (ParamSpec& p : extra) params.push_back(std::move(p));
  params.push_back({.name = "side",
                    .type = ParamType::Enum,
                    .default_value = "outer",
                    .doc = docs.side,
                    .choices = choice_names(kSides)});
  params.push_back({.name = "normal",
                    .type = ParamType::Enum,
                    .default_value = "geometric",
                    .doc = docs.normal,
                    .choices = choice_names(kNormalSources)});
  params.push_back(
      {.name = "penetration", .type = ParamType::Float, .default_value = -1.0, .doc = docs.penetration});
  params.push_back(
      {.name = "min_speed", .type = ParamType::Float, .default_value = -1.0, .doc = docs.min_speed});
  return params;
}

void check_proximity_params(const ParamView& p) {
  const ParamValue& t = p.raw("threshold");
  if (t.is_number() && t.get<double>() < 0)
    throw NodeError("threshold", t.dump() + " is below the minimum 0");
  parse_length(t, "threshold");
}

double read_proximity_settings(const ComputeContext& ctx, const Samples& samples, ProximitySettings& cfg) {
  const ParamView& p = ctx.params();
  const double threshold = threshold_in_scene_units(p.raw("threshold"), samples);
  cfg.threshold = float(threshold);
  cfg.min_speed = effective_min_speed(p.get_float("min_speed"), threshold);
  cfg.side = p.get_enum("side", kSides);
  cfg.normal = p.get_enum("normal", kNormalSources);
  cfg.penetration = float(p.get_float("penetration"));
  cfg.memory_budget = ctx.memory_budget();
  return threshold;
}

void set_proximity_outputs(ComputeContext& ctx, const std::shared_ptr<const Samples>& samples,
                           double threshold, float min_speed, bool point_samples,
                           const std::function<StreamResult()>& make) {
  auto result = map_proximity_errors([&] {
    auto r = make();
    for (const auto& w : setup_warnings(*samples, threshold, point_samples)) ctx.warn(w);
    return r;
  });
  // Whether there are any contacts is known only once they are computed: the consumer says so.
  result.contacts->when_empty = [samples, threshold, min_speed] {
    return no_contacts_warning(*samples, threshold, min_speed);
  };
  ctx.set_output("contacts", result.contacts);
  ctx.set_output("layout", result.layout);
  ctx.progress(1.0);
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
