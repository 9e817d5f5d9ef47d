#pragma once
// What the histogram node and its sharded forms (histogram.partial, histogram.merge) share: the params,
// their reading, the streaming sum and the output images. One place, so a merged shard run gives the bytes
// of one histogram node.
#include <vector>

#include "image/histogram.h"
#include "image/histogram_shard.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {

// The params every histogram form reads, then `extra` (a form's own).
std::vector<ParamSpec> histogram_param_specs(std::vector<ParamSpec> extra = {});
std::string histogram_doc();
// The outputs of histogram and histogram.merge: "image", "direction", "min_distance", "max_depth".
std::vector<PortSpec> histogram_outputs();
// The inputs of histogram and histogram.partial: "contacts" (documented by `contacts_doc`) and the
// optional "size_of".
std::vector<PortSpec> histogram_inputs(const std::string& contacts_doc);
// The params; with resolution "auto", the size of the "size_of" input when `has_size_of`, else 1024x1024.
HistogramParams histogram_params(const ComputeContext& ctx, bool has_size_of);

// Sums the contacts on the "contacts" port over the sampled times `range` (all of them if null): a
// ContactStream chunk by chunk, or a materialized list (only whole). Returns the partial sums.
std::shared_ptr<const HistogramPartial> accumulate_contacts(ComputeContext& ctx, const HistogramParams& hp,
                                                            const TimeRange* range);

// Sets "image" and "direction" from the sums.
void set_histogram_outputs(ComputeContext& ctx, const HistogramAccumulator& acc);

}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
