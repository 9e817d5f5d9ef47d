// util.fail: always fails while computing. For tests of error reporting and of outputs left intact.
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "util.fail";
  s.doc =
      "Fails while computing with `message`. For tests: a node error must leave outputs and cache intact.";
  s.inputs = {{"in", "any", "anything (ignored)", false}};
  s.outputs = {{"out", "number", "never produced"}};
  s.params = {{"message", ParamType::String, "deliberate failure", "the error message"}};
  s.cache = CachePolicy::None;
  return s;
}
void compute(ComputeContext& ctx) { throw NodeError("message", ctx.params().get_string("message")); }
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
