#pragma once
// graphrun --shard K/N and --merge-shards DIR: one run split over the sampled times into N processes (or
// Slurm tasks), each writing the exact partial sums of the graph's histograms, and a merge that adds them up
// in shard order and runs everything downstream once: the outputs are the bytes of one unsplit run.
#include <string>

#include "load.h"
#include "shard_plan.h"
#include "texgraph/texgraph.h"

namespace graphrun {

// Evaluates the graph up to its histograms over shard `shard`'s sampled times and writes, under the
// request's --out folder, shard-K-of-N.<node>.sums for each histogram and then (last, so its presence
// means the shard is complete) the manifest shard-K-of-N.json. Returns the evaluation (for stats and
// warnings); throws what evaluation throws.
texgraph::EvalResult run_shard(const GraphRequest& request, const ShardSpec& shard,
                               texgraph::Evaluator& evaluator, const texgraph::EvalOptions& options,
                               bool quiet);

// The graph with each histogram replaced by the merge of the shards in `dir` (checked first: throws
// texgraph::GraphError naming a missing, corrupt or foreign shard file), ready to evaluate as usual.
LoadedGraph load_merged_graph(const GraphRequest& request, const std::string& dir);

}  // namespace graphrun
