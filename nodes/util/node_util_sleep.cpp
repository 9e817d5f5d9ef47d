// util.sleep: waits, then passes its input on. For scheduler and cancellation tests.
#include <chrono>
#include <thread>

#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "util.sleep",
      .doc =
          "Waits `ms` milliseconds (checking for cancellation), then outputs its input plus `add`. For tests "
          "of scheduling, caching and interruption.",
      .inputs = {{.name = "in",
                  .type = "number",
                  .doc = "number to pass on (0 if unconnected)",
                  .required = false}},
      .outputs = {{.name = "out", .type = "number", .doc = "in + add"}},
      .params =
          {{.name = "ms",
            .type = ParamType::Int,
            .default_value = 100,
            .doc = "how long to wait",
            .min = 0.0,
            .max = 3600000.0},
           {.name = "add", .type = ParamType::Float, .default_value = 0.0, .doc = "added to the input"}},
  };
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
