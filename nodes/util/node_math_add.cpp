// math.add: the sum of its inputs plus a constant.
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "math.add";
  s.doc = "Sum of the numbers on its inputs plus `offset`. Utility node (tests, framework benchmarks).";
  s.inputs = {{"values", "number", "numbers to add", false, true}};
  s.outputs = {{"sum", "number", "the sum"}};
  s.params = {{"offset", ParamType::Float, 0.0, "added to the sum"}};
  s.cache = CachePolicy::Memory;
  return s;
}
void compute(ComputeContext& ctx) {
  double sum = ctx.params().get_float("offset");
  for (auto& v : ctx.inputs("values")) sum += std::dynamic_pointer_cast<const Number>(v)->value;
  ctx.set_output("sum", std::make_shared<Number>(sum));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
