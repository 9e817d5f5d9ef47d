// proximity.texels: every texel of the scratchee's UV layout tested against the scratcher's surface
// at every sampled time (thin adapter over texel_bake.h, which documents culling, side and fields).
#include "proximity/node_proximity_common.h"
#include "proximity/texel_bake.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeSpec spec() {
  return {
      .type = "proximity.texels",
      .version = 4,  // 4: min_speed, threshold with a unit; contacts as a stream
      .doc =
          "Texel-space proximity (how Blender's Dynamic Paint bakes): each texel of the scratchee's UV "
          "layout whose 3D point is within the threshold of the scratcher's surface at a sampled time "
          "becomes a contact at the texel centre's UV, with the same fields as proximity.filter (point_id "
          "= texel index, previous = -1). Only texels near the scratcher are queried. side 'outer' drops "
          "texels facing away from the scratcher unless it is inside the surface by at most 'penetration' "
          "without the scratchee in between; 'both' keeps either side. Needs a samples value that provides "
          "the scratcher's triangles.",
      .inputs = {{.name = "samples", .type = "samples", .doc = "animation.sample's scratcher and scratchee"}},
      .outputs = {{.name = "contacts",
                   .type = "contacts",
                   .doc = "one contact per texel and sampled time within the threshold"},
                  {.name = "layout",
                   .type = "uvlayout",
                   .doc = "the scratchee's UVs, triangles and UV island ids"}},
      .params = proximity::proximity_params(
          {
              .threshold = "max texel-to-scratcher distance: scene units, or a length with a unit (\"2mm\", "
                           "\"0.5cm\") in the unit the scene file declares",
              .side = "'outer': only texels whose surface faces the scratcher (or that it penetrates by at "
                      "most 'penetration'); 'both': either side",
              .normal = "the texel's normal for 'outer': the triangle's ('geometric') or the interpolated "
                        "vertex normal ('shading')",
              .penetration = "side 'outer': how far inside the surface the scratcher may be and still count, "
                             "scene units; negative means half the threshold",
              .min_speed = "relative sliding speed (scene units per second) below which a contact is not a "
                           "scratch; 0 keeps every contact; negative: 1% of the threshold per second",
          },
          {{.name = "resolution",
            .type = ParamType::IntPair,
            .default_value = ParamValue::array({1024, 1024}),
            .doc = "[width, height] of the texel grid per UDIM tile",
            .min = 1.0,
            .max = 65535.0}}),
      .check_params = proximity::check_proximity_params,
  };
}

void compute(ComputeContext& ctx) {
  auto samples = ctx.input_as<Samples>("samples");
  if (!samples) throw NodeError("the 'samples' input is not a samples value");
  proximity::TexelSettings cfg;
  const double threshold = proximity::read_proximity_settings(ctx, *samples, cfg);
  const auto [w, h] = ctx.params().get_int_pair("resolution");
  if (w < 1 || h < 1 || w > 65535 || h > 65535)
    throw NodeError("resolution", "must be between 1 and 65535 texels on each side");
  ctx.check_image_size("resolution", w, h, 1);
  cfg.width = int(w), cfg.height = int(h);
  cfg.node_id = ctx.node_id();
  // Checked and rasterized here; the contacts are computed as consumers stream (histogram) or read them.
  proximity::set_proximity_outputs(ctx, samples, threshold, cfg.min_speed, false,
                                   [&] { return proximity::texel_contact_stream(samples, cfg); });
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
