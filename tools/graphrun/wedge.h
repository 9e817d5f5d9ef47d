#pragma once
// Wedging (Houdini's word): run one graph over a grid of parameter values, reusing every cached
// upstream result, writing each variant to its own folder, and tiling a labelled contact sheet.
#include <string>
#include <vector>

#include "texgraph/texgraph.h"

namespace graphrun {

// `wedges` are "NAME=V1,V2,..." (values are JSON, split at top-level commas: frames=[1,64],[1,128]).
// Returns graphrun's exit code.
int run_wedges(const texgraph::Graph& graph, const std::vector<std::string>& wedges,
               const std::string& out_dir, bool allow_outside, texgraph::Evaluator& evaluator,
               const texgraph::EvalOptions& options, const std::string& sheet_image, bool quiet);

// Splits "a,[1,2],{"x":1}" at commas outside brackets and quotes.
std::vector<std::string> split_wedge_values(const std::string& list);

}  // namespace graphrun
