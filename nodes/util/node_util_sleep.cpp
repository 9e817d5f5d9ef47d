// util.sleep: waits, then passes its input on. For scheduler and cancellation tests.
#include <chrono>
#include <thread>

#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "util.sleep";
  s.doc =
      "Waits `ms` milliseconds (checking for cancellation), then outputs its input plus `add`. For tests of "
      "scheduling, caching and interruption.";
  s.inputs = {{"in", "number", "number to pass on (0 if unconnected)", false}};
  s.outputs = {{"out", "number", "in + add"}};
  s.params = {{"ms", ParamType::Int, 100, "how long to wait", 0.0, 3600000.0},
              {"add", ParamType::Float, 0.0, "added to the input"}};
  return s;
}
void compute(ComputeContext& ctx) {
  auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ctx.params().get_int("ms"));
  auto start = std::chrono::steady_clock::now();
  double total = double(ctx.params().get_int("ms"));
  while (std::chrono::steady_clock::now() < until) {
    ctx.check_cancelled();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (total > 0)
      ctx.progress(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
          total);
  }
  auto in = ctx.input_as<Number>("in");
  ctx.set_output("out", std::make_shared<Number>((in ? in->value : 0.0) + ctx.params().get_float("add")));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
