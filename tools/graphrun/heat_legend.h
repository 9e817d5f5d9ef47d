#pragma once
// The heat map's legend for the report page: which colour stands for which value. The colormap node that
// feeds the heat-map writer is found in the graph, its normalisation recomputed from its input with its
// own parameters, and the ramp sampled, so the page's scale is the one the written heat map used.
#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace graphrun {

// {"node", "map", "normalize", "percentile", "norm", "stops": ["#rrggbb", ...] (t = 0 .. 1 evenly)}, or null
// when no colormap node feeds the image written as heatmap.* (nor any colormap node at all).
texgraph::json heat_legend(const texgraph::ResolvedGraph& graph, const texgraph::EvalResult& result);

}  // namespace graphrun
