// proximity.filter: closest points on the scratchee within the threshold, as contacts in its UV
// space (thin adapter over contact_extract.h, where side, weights and strokes are documented).
#include "proximity/contact_extract.h"
#include "proximity/node_proximity_common.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeSpec spec() {
  return {
      .type = "proximity.filter",
      .version = 4,  // 4: min_speed, threshold with a unit; contacts as a stream
      .doc =
          "For every sampled scratcher point at every sampled time, the closest point on the scratchee's "
          "surface (Embree BVH, queries bounded by the threshold); kept when its distance is within the "
          "threshold (inclusive), with its UV on the scratchee's UV set, 3D point, triangle, signed "
          "distance, depth (threshold - distance), Archard-style wear (depth x tangential sliding distance "
          "since the previous sample), sliding direction in UV space and the link to the same point's "
          "previous contact on the same UV island. side 'outer' ignores points on the far side of the "
          "surface they are closest to (beyond the penetration tolerance); 'both' is the thesis' "
          "behaviour. Also outputs the scratchee's UV layout.",
      .inputs = {{.name = "samples",
                  .type = "samples",
                  .doc = "animation.sample's scratcher points and scratchee surface"}},
      .outputs = {{.name = "contacts",
                   .type = "contacts",
                   .doc = "kept contacts, ordered by time, pair, scratcher point"},
                  {.name = "layout",
                   .type = "uvlayout",
                   .doc = "the scratchee's UVs, triangles and UV island ids"}},
      .params = proximity::proximity_params({
          .threshold = "max scratcher-to-surface distance: scene units, or a length with a unit (\"2mm\", "
                       "\"0.5cm\") in the unit the scene file declares",
          .side =
              "'outer': only points on the outer side of the surface they are closest to, or inside it by "
              "at most 'penetration' (distance is then negative); 'both': either side (the thesis)",
          .normal = "which normal decides the side: the triangle's ('geometric', by winding) or the "
                    "interpolated vertex normal ('shading')",
          .penetration = "side 'outer': how far inside the surface a point may be and still count, scene "
                         "units; negative means half the threshold",
          .min_speed = "relative sliding speed (scene units per second) below which a contact is not a "
                       "scratch; 0 keeps every contact (the thesis); negative: 1% of the threshold per "
                       "second, which drops parts moving rigidly together",
      }),
      .check_params = proximity::check_proximity_params,
  };
}

void compute(ComputeContext& ctx) {
  auto samples = ctx.input_as<Samples>("samples");
  if (!samples) throw NodeError("the 'samples' input is not a samples value");
  proximity::ProximitySettings cfg;
  const double threshold = proximity::read_proximity_settings(ctx, *samples, cfg);
  // Checked and prepared here; the contacts are computed as consumers stream (histogram) or read them.
  proximity::set_proximity_outputs(ctx, samples, threshold, cfg.min_speed, true,
                                   [&] { return proximity::filter_contact_stream(samples, cfg); });
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
