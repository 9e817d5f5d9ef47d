#pragma once
// nlohmann::json for hosts that use it: conversions between ParamValue and nlohmann::json (JsonValue, the
// "json" value that flows along edges, is in texgraph/json_value.h, which includes this). The rest of the
// public headers do not include a JSON library (a host that includes only texgraph/texgraph.h compiles
// none); these two include <nlohmann/json.hpp>.
//   nlohmann::json j = texgraph::to_json(graph.parameters().at("threshold").value);
//   graph.set("frames", texgraph::to_param_value(nlohmann::json::array({0, 48})));
// The ADL hooks below also let nlohmann convert by itself: `nlohmann::json j = value;`,
// `j.get<texgraph::ParamValue>()`.
#include <nlohmann/json.hpp>

#include "texgraph/param_value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

using json = nlohmann::json;

// Exact both ways: kinds (integer, unsigned, float), key order and dump() text are kept.
nlohmann::json to_json(const ParamValue& value);
ParamValue to_param_value(const nlohmann::json& value);

inline void to_json(nlohmann::json& j, const ParamValue& value) { j = to_json(value); }
inline void from_json(const nlohmann::json& j, ParamValue& value) { value = to_param_value(j); }

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
