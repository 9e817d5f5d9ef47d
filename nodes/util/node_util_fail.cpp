// util.fail: always fails while computing. For tests of error reporting and of outputs left intact.
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "util.fail",
      .doc =
          "Fails while computing with `message`. For tests: a node error must leave outputs and cache "
          "intact.",
      .inputs = {{.name = "in", .type = "any", .doc = "anything (ignored)", .required = false}},
      .outputs = {{.name = "out", .type = "number", .doc = "never produced"}},
      .params = {{.name = "message",
                  .type = ParamType::String,
                  .default_value = "deliberate failure",
                  .doc = "the error message"}},
      .cache = CachePolicy::None,
  };
}
void compute(ComputeContext& ctx) { throw NodeError("message", ctx.params().get_string("message")); }
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
