#include "image/node_histogram_common.h"

#include <memory>

#include "image/buffer.h"
#include "image/node_common.h"
#include "texgraph/domain/contacts.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {

std::string histogram_doc() {
  return "Bins contacts into a float image, one bin per texel (the thesis' 2D histogram): counts, or the sum "
         "of "
         "a per-contact weight. Texel (x, y), row 0 at the top, covers u in [x/W, (x+1)/W) and "
         "v in [1-(y+1)/H, 1-y/H). Contacts outside 0..1 go to their UDIM tile (1001 + u + 10 v); one tile "
         "per "
         "tile present, always 1001. Contacts with u outside [0, 10) or v outside [0, 100) are dropped. "
         "'direction' holds sum w*(cos 2t, sin 2t) of each texel's sliding directions (UV space, angle t "
         "from "
         "+U towards +V): the axial mean direction is 0.5*atan2(G, R). With 'extremes', 'min_distance' "
         "and 'max_depth' hold, per texel, the least distance (+infinity where there is no contact) and the "
         "greatest depth (0 where there is none) of the contacts the texel contains.";
}

std::vector<ParamSpec> histogram_param_specs(std::vector<ParamSpec> extra) {
  std::vector<ParamSpec> params = {
      auto_resolution_spec("[width, height] of each tile, or \"auto\": the size of 'size_of' (1024x1024 "
                           "when it is not connected)"),
      {.name = "weight",
       .type = ParamType::Enum,
       .default_value = "count",
       .doc = "what a contact adds: count (1, the thesis), depth (threshold - distance) or wear (depth x "
              "sliding distance, Archard-style)",
       .choices = choice_names(kHistWeights)},
      {.name = "splat",
       .type = ParamType::Enum,
       .default_value = "nearest",
       .doc = "nearest: the texel containing the contact (the thesis); bilinear: split between the 4 nearest "
              "texel centres (less grain); segment: spread along the stroke from the same point's previous "
              "contact (continuous scratches under fast motion)",
       .choices = choice_names(kSplats)},
      {.name = "direction",
       .type = ParamType::Bool,
       .default_value = true,
       .doc = "also sum the 'direction' map (two more channels: three times the memory); false leaves "
              "'direction' without tiles"},
      {.name = "extremes",
       .type = ParamType::Bool,
       .default_value = false,
       .doc = "also keep each texel's least distance and greatest depth (the 'extremes' map, 16 more bytes "
              "per texel); false leaves 'extremes' without tiles"},
  };
  for (ParamSpec& p : extra) params.push_back(std::move(p));
  return params;
}

std::vector<PortSpec> histogram_outputs() {
  return {
      {.name = "image", .type = "image", .doc = "1 channel per tile: the sum of weights (data)"},
      {.name = "direction", .type = "image", .doc = "2 channels per tile: sum w cos 2t, sum w sin 2t (data)"},
      {.name = "min_distance",
       .type = "image",
       .doc = "with 'extremes', 1 channel per tile: the least distance of a contact in the texel (+inf where "
              "there is none) (data)"},
      {.name = "max_depth",
       .type = "image",
       .doc = "with 'extremes', 1 channel per tile: the greatest depth of a contact in the texel (0 where "
              "there is none) (data)"}};
}

std::vector<PortSpec> histogram_inputs(const std::string& contacts_doc) {
  return {{.name = "contacts", .type = "contacts", .doc = contacts_doc},
          {.name = "size_of",
           .type = "image",
           .doc = "optional: with resolution \"auto\", the tiles take this image's size (its first tile)",
           .required = false}};
}

HistogramParams histogram_params(const ComputeContext& ctx, bool has_size_of) {
  const ParamView& p = ctx.params();
  HistogramParams hp;
  const auto like = has_size_of && resolution_is_auto(p) ? image_input(ctx, "size_of", false) : nullptr;
  std::tie(hp.width, hp.height) = auto_resolution_param(ctx, 3, like.get(), kDefaultMapSize);
  hp.weight = p.get_enum("weight", kHistWeights);
  hp.splat = p.get_enum("splat", kSplats);
  hp.direction = p.get_bool("direction");
  hp.extremes = p.get_bool("extremes");
  return hp;
}

std::shared_ptr<const HistogramPartial> accumulate_contacts(ComputeContext& ctx, const HistogramParams& hp,
                                                            const TimeRange* range) {
  const ValuePtr input = ctx.input_lazy("contacts");
  const auto stream = std::dynamic_pointer_cast<const ContactStream>(input);
  const auto contacts = std::dynamic_pointer_cast<const Contacts>(input);
  if (!stream && !contacts) throw NodeError("contacts", "expects contacts");
  if (range && !stream)
    throw NodeError(
        "contacts",
        "these contacts are a list, not a stream of sampled times: they cannot be split into shards");
  ctx.progress(0.0);
  // Streamed contacts are summed chunk by chunk as they are produced: the list never exists whole.
  size_t summed = 0;
  // A stream that sums its own contacts per UV (texel mode) gives the same sums without listing them.
  const auto* sums = dynamic_cast<const UvSumSource*>(stream.get());
  const bool presummed = sums && hp.splat != Splat::Bilinear;
  HistogramAccumulator acc = blame("weight", [&] {
    HistogramAccumulator a(hp, ctx.memory_budget());
    const auto progress = [&](double f) {
      ctx.check_cancelled();
      ctx.progress(0.95 * f);
    };
    if (presummed)
      sums->uv_sums(
          range ? range->begin : 0, range ? range->end : stream->time_count(), hp.weight, hp.direction,
          [&](std::span<const UvSums> batch) {
            for (const UvSums& e : batch) summed += e.contacts;
            a.add(batch);
          },
          progress);
    else if (stream)
      stream->stream(
          range ? range->begin : 0, range ? range->end : stream->time_count(),
          [&](const Contacts& chunk, size_t first) {
            summed += chunk.size() - first;
            a.add(chunk, first);
          },
          progress);
    else {
      a.add(*contacts);
      summed = contacts->size();
    }
    return a;
  });
  ctx.check_cancelled();
  // Only now is it known whether the stream held any contacts: its producer left the warning to us. One
  // shard without contacts says nothing about the whole run.
  if (!range && stream && summed == 0 && stream->when_empty)
    for (auto& warning : stream->when_empty()) ctx.warn(std::move(warning));
  return std::make_shared<HistogramPartial>(std::move(acc), summed);
}

void set_histogram_outputs(ComputeContext& ctx, const HistogramAccumulator& acc) {
  HistogramResult r = acc.result();
  auto image = std::make_shared<Image>();
  auto direction = std::make_shared<Image>();
  auto min_distance = std::make_shared<Image>();
  auto max_depth = std::make_shared<Image>();
  image->role = direction->role = min_distance->role = max_depth->role = ImageRole::Data;
  image->tiles = std::move(r.image);
  direction->tiles = std::move(r.direction);
  // One map each: a 2-channel image would be written as luminance and alpha.
  for (const ImageTile& t : r.extremes) {
    ImageTile lo{t.udim, make_buffer(t.buffer.width, t.buffer.height, 1)};
    ImageTile hi{t.udim, make_buffer(t.buffer.width, t.buffer.height, 1)};
    const size_t n = size_t(t.buffer.width) * size_t(t.buffer.height);
    for (size_t k = 0; k < n; ++k)
      lo.buffer.pixels[k] = t.buffer.pixels[2 * k], hi.buffer.pixels[k] = t.buffer.pixels[2 * k + 1];
    min_distance->tiles.push_back(std::move(lo));
    max_depth->tiles.push_back(std::move(hi));
  }
  r.extremes.clear();
  ctx.set_output("image", image);
  ctx.set_output("direction", direction);
  ctx.set_output("min_distance", min_distance);
  ctx.set_output("max_depth", max_depth);
  ctx.progress(1.0);
}

}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
