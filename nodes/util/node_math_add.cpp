// math.add: the sum of its inputs plus a constant.
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "math.add",
      .doc = "Sum of the numbers on its inputs plus `offset`. Utility node (tests, framework benchmarks).",
      .inputs =
          {{.name = "values", .type = "number", .doc = "numbers to add", .required = false, .multi = true}},
      .outputs = {{.name = "sum", .type = "number", .doc = "the sum"}},
      .params =
          {{.name = "offset", .type = ParamType::Float, .default_value = 0.0, .doc = "added to the sum"}},
      .cache = CachePolicy::Memory,
  };
}
void compute(ComputeContext& ctx) {
  double sum = ctx.params().get_float("offset");
  for (auto& v : ctx.inputs("values")) sum += std::dynamic_pointer_cast<const Number>(v)->value;
  ctx.set_output("sum", std::make_shared<Number>(sum));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
