// histogram: contacts binned into a texel grid per UDIM tile (thesis figure 3.6), plus the axial
// direction map that pattern.scratches can follow.
#include <memory>

#include "image/histogram.h"
#include "image/node_common.h"
#include "texgraph/contacts.h"

namespace texgraph::imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "histogram";
  s.version = 3;  // 3: exact fixed-point sums (order-independent, mergeable)
  s.doc =
      "Bins contacts into a float image, one bin per texel (the thesis' 2D histogram): counts, or the sum of "
      "a per-contact weight. Texel (x, y), row 0 at the top, covers u in [x/W, (x+1)/W) and "
      "v in [1-(y+1)/H, 1-y/H). Contacts outside 0..1 go to their UDIM tile (1001 + u + 10 v); one tile per "
      "tile present, always 1001. Contacts with u outside [0, 10) or v outside [0, 100) are dropped. "
      "'direction' holds sum w*(cos 2t, sin 2t) of each texel's sliding directions (UV space, angle t from "
      "+U "
      "towards +V): the axial mean direction is 0.5*atan2(G, R).";
  s.inputs = {{"contacts", "contacts", "contacts in the scratchee's UV space"}};
  s.outputs = {{"image", "image", "1 channel per tile: the sum of weights (data)"},
               {"direction", "image", "2 channels per tile: sum w cos 2t, sum w sin 2t (data)"}};
  s.params = {
      {"resolution", ParamType::IntPair, json::array({1024, 1024}), "[width, height] of each tile", 1.0,
       65536.0},
      {"weight",
       ParamType::Enum,
       "count",
       "what a contact adds: count (1, the thesis), depth (threshold - distance) "
       "or wear (depth x sliding distance, Archard-style)",
       {},
       {},
       {"count", "depth", "wear"}},
      {"splat",
       ParamType::Enum,
       "nearest",
       "nearest: the texel containing the contact (the thesis); bilinear: split "
       "between the 4 nearest texel centres (less grain); segment: spread along "
       "the stroke from the same point's previous contact (continuous scratches "
       "under fast motion)",
       {},
       {},
       {"nearest", "bilinear", "segment"}},
      {"direction", ParamType::Bool, true,
       "also sum the 'direction' map (two more channels: three times the memory); false leaves "
       "'direction' without tiles"},
  };
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  const ValuePtr input = ctx.input_lazy("contacts");
  const auto stream = std::dynamic_pointer_cast<const ContactStream>(input);
  const auto contacts = std::dynamic_pointer_cast<const Contacts>(input);
  if (!stream && !contacts) throw NodeError("contacts", "expects contacts");
  HistogramParams hp;
  std::tie(hp.width, hp.height) = resolution_param(ctx, "resolution", 3);
  const std::string w = p.get_string("weight"), sp = p.get_string("splat");
  hp.weight = w == "depth" ? HistWeight::Depth : w == "wear" ? HistWeight::Wear : HistWeight::Count;
  hp.splat = sp == "bilinear" ? Splat::Bilinear : sp == "segment" ? Splat::Segment : Splat::Nearest;
  hp.direction = p.get_bool("direction");
  ctx.progress(0.0);
  // Streamed contacts are summed chunk by chunk as they are produced: the list never exists whole.
  size_t streamed = 0;
  HistogramResult r = blame("weight", [&] {
    HistogramAccumulator acc(hp, ctx.memory_budget());
    if (stream)
      stream->stream(
          0, stream->time_count(),
          [&](const Contacts& chunk, size_t first) {
            streamed += chunk.size() - first;
            acc.add(chunk, first);
          },
          [&](double f) {
            ctx.check_cancelled();
            ctx.progress(0.95 * f);
          });
    else
      acc.add(*contacts);
    return acc.result();
  });
  ctx.check_cancelled();
  // Only now is it known whether the stream held any contacts: its producer left the warning to us.
  if (stream && streamed == 0 && stream->when_empty)
    for (auto& warning : stream->when_empty()) ctx.warn(std::move(warning));
  auto image = std::make_shared<Image>();
  auto direction = std::make_shared<Image>();
  image->role = direction->role = ImageRole::Data;
  image->tiles = std::move(r.image);
  direction->tiles = std::move(r.direction);
  ctx.set_output("image", image);
  ctx.set_output("direction", direction);
  ctx.progress(1.0);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace texgraph::imaging::nodes
