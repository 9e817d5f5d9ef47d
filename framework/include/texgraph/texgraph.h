#pragma once
// The public API of texgraph for applications that embed it:
//
//   auto graph = texgraph::Graph::load_file("scratch_default.json");
//   graph.set("threshold", 2.0);
//   texgraph::Evaluator evaluator;                       // owns the in-process cache
//   auto result = evaluator.evaluate(graph.resolve("out"), {});
//   auto image = std::dynamic_pointer_cast<const texgraph::Image>(result.value("hist"));
//
// Errors are exceptions: GraphError (invalid graph, exit code 2 in graphrun), ComputeError (a node
// failed, 3), CancelledError (130). No Embree, Assimp, TBB or OpenImageIO types cross this boundary, and
// no JSON library: params are ParamValues; texgraph/json.h (not included here) converts them to and from
// nlohmann::json and declares JsonValue, the "json" values of scene.info and report.hotspots.
#include "texgraph/domain/contacts.h"
#include "texgraph/domain/samples.h"
#include "texgraph/domain/uv_layout.h"
#include "texgraph/errors.h"
#include "texgraph/evaluate.h"
#include "texgraph/graph.h"
#include "texgraph/graph_builder.h"
#include "texgraph/image.h"
#include "texgraph/log.h"
#include "texgraph/node.h"
#include "texgraph/param_value.h"
#include "texgraph/part_set.h"
#include "texgraph/registry.h"
#include "texgraph/value.h"
#include "texgraph/version.h"
