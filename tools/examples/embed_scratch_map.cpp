// Embedding texgraph in an application: a complete, small host program.
//
//   1. route texgraph's log into the host's own logger
//   2. register a node type the host defines (here: the share of the map that is scratched)
//   3. build a scratch-density graph that uses it, from JSON, and evaluate it in memory
//   4. change an exposed parameter and evaluate again: only the nodes the change reaches recompute
//
// Build it against an installed texgraph with find_package(texgraph CONFIG) and
// target_link_libraries(app PRIVATE texgraph::texgraph), or `pkg-config --cflags --libs texgraph`.
#include <texgraph/texgraph.h>

#include <algorithm>
#include <cstdio>
#include <memory>

namespace {

// The host's node type. Like a built-in one it declares ports and params, then computes; the
// framework validates params, caches the result under a key that covers them, and reports errors
// as "<graph>: node '<id>' param '<p>': <message>".
texgraph::NodeSpec coverage_spec() {
  return {
      .type = "host.coverage",
      .doc = "Share of the texels of channel 0 above `level` (how much of the part is scratched).",
      .inputs = {{.name = "image", .type = "image", .doc = "a density or count map"}},
      .outputs = {{.name = "share", .type = "number", .doc = "fraction of texels above level, in [0, 1]"}},
      .params = {{.name = "level",
                  .type = texgraph::ParamType::Float,
                  .default_value = 0.0,
                  .doc = "texels above this count as scratched",
                  .min = 0.0}},
      .cache = texgraph::CachePolicy::Memory,  // cheap: never worth a disk entry
  };
}

void coverage(texgraph::ComputeContext& ctx) {
  auto image = ctx.input_as<texgraph::Image>("image");
  if (!image) throw texgraph::NodeError("image", "expects an image");
  const texgraph::ImageBuffer& b = image->first();
  const double level = ctx.params().get_float("level");
  size_t above = 0;
  for (int y = 0; y < b.height; ++y) {
    ctx.check_cancelled();
    for (int x = 0; x < b.width; ++x) above += b.at(x, y, 0) > level;
  }
  ctx.set_output("share", std::make_shared<texgraph::Number>(double(above) / (double(b.width) * b.height)));
}

// The thesis' pipeline up to the filtered histogram, on the built-in pendulum, kept small so the
// example runs in about a second.
constexpr const char* kGraph = R"({
  "texgraph": 1,
  "description": "scratch density of the built-in pendulum, and how much of the plate it covers",
  "parameters": {
    "threshold": { "default": 1.5, "bind": ["contacts.threshold"], "min": 0, "doc": "scene units" }
  },
  "nodes": {
    "scene":    { "type": "scene.load", "params": { "source": "builtin:pendulum" } },
    "sample":   { "type": "animation.sample", "inputs": { "scene": "scene" }, "params": { "frames": [1, 64] } },
    "contacts": { "type": "proximity.filter", "inputs": { "samples": "sample" } },
    "hist":     { "type": "histogram", "inputs": { "contacts": "contacts.contacts" }, "params": { "resolution": [128, 128] } },
    "smooth":   { "type": "filter.box", "inputs": { "image": "hist.image" }, "params": { "radius": 2 } },
    "covered":  { "type": "host.coverage", "inputs": { "image": "smooth" } }
  },
  "outputs": ["smooth", "covered"]
})";

void print_run(const char* title, const texgraph::EvalResult& r) {
  std::printf("%s: %zu of %zu nodes computed in %.2f s\n  recomputed:", title, r.computed_count(),
              r.nodes.size(), r.total_seconds);
  for (auto& n : r.nodes)
    if (n.computed) std::printf(" %s", n.id.c_str());
  std::printf("\n  cache hits:");
  for (auto& n : r.nodes)
    if (!n.computed) std::printf(" %s", n.id.c_str());
  auto density = std::dynamic_pointer_cast<const texgraph::Image>(r.value("smooth"));
  auto share = std::dynamic_pointer_cast<const texgraph::Number>(r.value("covered"));
  const auto& px = density->first().pixels;
  std::printf("\n  density %dx%d, peak %.2f; %.1f%% of the plate scratched\n", density->first().width,
              density->first().height, *std::max_element(px.begin(), px.end()), 100 * share->value);
}

}  // namespace

int main() {
  // 1. Messages go to the host's logger (stderr here) instead of texgraph's default.
  texgraph::set_log_callback([](texgraph::LogLevel level, const std::string& message) {
    std::fprintf(stderr, "[host log, %s] %s\n", level >= texgraph::LogLevel::Warning ? "warning" : "info",
                 message.c_str());
  });
  // 2. The host's node type, usable from graph JSON from now on.
  texgraph::register_node_type(coverage_spec(), coverage);

  try {
    // 3. Load and evaluate in memory. Nothing is written: no node here writes files.
    auto graph = texgraph::Graph::load_string(kGraph, ".", "example.json");
    texgraph::CacheOptions cache;
    cache.use_disk = false;                // in-process cache only; the default also keeps a disk cache
    texgraph::Evaluator evaluator(cache);  // keep it: it holds the cache between evaluations
    texgraph::CancelToken cancel;          // a UI's Cancel button would call cancel.cancel()
    texgraph::EvalOptions options;
    options.cancel = &cancel;
    options.progress = [](const std::string& node, double fraction) { /* drive a progress bar */ };
    print_run("first evaluation", evaluator.evaluate(graph.resolve("out"), options));

    // 4. A parameter change: the scene and its sampling are cache hits, the rest recomputes.
    graph.set("threshold", 0.75);
    print_run("after threshold = 0.75", evaluator.evaluate(graph.resolve("out"), options));
  } catch (const texgraph::GraphError& e) {  // invalid graph or value: nothing computed
    std::fprintf(stderr, "invalid graph:\n%s\n", e.what());
    return 2;
  } catch (const texgraph::ComputeError& e) {  // a node failed; e.node() says which
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  } catch (const texgraph::CancelledError&) {
    std::fprintf(stderr, "cancelled\n");
    return 130;
  }
  texgraph::set_log_callback(nullptr);
  return 0;
}
