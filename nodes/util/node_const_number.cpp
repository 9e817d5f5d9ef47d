// const.number: a number, for wiring and tests.
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "const.number",
      .doc = "A constant number. Utility node for wiring parameters and for tests.",
      .outputs = {{.name = "value", .type = "number", .doc = "the number"}},
      .params =
          {{.name = "value", .type = ParamType::Float, .default_value = 0.0, .doc = "the number to output"}},
      .cache = CachePolicy::Memory,
  };
}
void compute(ComputeContext& ctx) {
  ctx.set_output("value", std::make_shared<Number>(ctx.params().get_float("value")));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
