// const.number: a number, for wiring and tests.
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "const.number";
  s.doc = "A constant number. Utility node for wiring parameters and for tests.";
  s.outputs = {{"value", "number", "the number"}};
  s.params = {{"value", ParamType::Float, 0.0, "the number to output"}};
  s.cache = CachePolicy::Memory;
  return s;
}
void compute(ComputeContext& ctx) {
  ctx.set_output("value", std::make_shared<Number>(ctx.params().get_float("value")));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
