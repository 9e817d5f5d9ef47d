#pragma once
// What proximity.filter and proximity.texels share: the params that set ProximitySettings (each node
// words their docs for what it tests, points or texels), their check, their reading, and the outputs.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "proximity/contact_extract.h"
#include "texgraph/export.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

struct ProximityParamDocs {
  std::string threshold, side, normal, penetration, min_speed;
};

// threshold, then `extra` (the node's own), then side, normal, penetration and min_speed.
std::vector<ParamSpec> proximity_params(const ProximityParamDocs& docs, std::vector<ParamSpec> extra = {});

// NodeSpec::check_params of both nodes: a threshold that is not a length is a graph error (exit 2),
// found before anything runs.
void check_proximity_params(const ParamView& p);

// The settings the params give, the threshold converted to `samples`' scene units; returns that
// threshold.
double read_proximity_settings(const ComputeContext& ctx, const Samples& samples, ProximitySettings& cfg);

// Sets "contacts" and "layout" from `make()` (the kernel's stream, its errors named by param), after
// the warnings known before any contact is computed; the contacts warn when the consumer finds none.
void set_proximity_outputs(ComputeContext& ctx, const std::shared_ptr<const Samples>& samples,
                           double threshold, float min_speed, bool point_samples,
                           const std::function<StreamResult()>& make);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
