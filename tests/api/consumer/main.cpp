// An embedding application in miniature: registers its own node type, evaluates a graph in memory,
// changes a parameter and evaluates again, and checks that the library finds its shipped graphs.
#include <texgraph/texgraph.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace {

int failures = 0;
void check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  failures += !ok;
}

void triple(texgraph::ComputeContext& ctx) {
  ctx.set_output("out", std::make_shared<texgraph::Number>(3 * ctx.input_as<texgraph::Number>("in")->value));
}

}  // namespace

int main() {
  texgraph::register_node_type({.type = "consumer.triple",
                                .doc = "Three times its input.",
                                .inputs = {{.name = "in", .type = "number", .doc = "a number"}},
                                .outputs = {{.name = "out", .type = "number", .doc = "three times it"}},
                                .cache = texgraph::CachePolicy::Memory},
                               triple);

  try {
    auto graph = texgraph::Graph::load_string(R"({
      "texgraph": 1,
      "parameters": { "x": { "default": 2, "bind": ["x.value"] } },
      "nodes": {
        "x":   { "type": "const.number" },
        "y":   { "type": "consumer.triple", "inputs": { "in": "x" } },
        "img": { "type": "util.gradient", "params": { "resolution": [2, 2], "channels": 1 } }
      }
    })",
                                              std::filesystem::temp_directory_path(), "consumer.json");
    texgraph::CacheOptions cache;
    cache.use_disk = false;
    texgraph::Evaluator evaluator(cache);
    auto out = std::filesystem::temp_directory_path() / "texgraph-consumer-out";
    auto r = evaluator.evaluate(graph.resolve(out));
    auto y = std::dynamic_pointer_cast<const texgraph::Number>(r.value("y"));
    check(y && y->value == 6, "host node evaluated in memory (3 * 2)");
    auto img = std::dynamic_pointer_cast<const texgraph::Image>(r.value("img"));
    check(img && img->first().width == 2 && img->first().at(1, 0) == 0.75f, "image value in memory");

    graph.set("x", 5);
    r = evaluator.evaluate(graph.resolve(out));
    y = std::dynamic_pointer_cast<const texgraph::Number>(r.value("y"));
    check(y && y->value == 15 && r.computed_count() == 2, "after a change only x and y recompute");
  } catch (const std::exception& e) {
    std::printf("FAILED: %s\n", e.what());
    return 1;
  }

  // The library locates the shipped graphs next to itself, under the installed prefix.
  auto dirs = texgraph::shipped_graph_dirs();
  auto expected = std::filesystem::weakly_canonical(CONSUMER_GRAPHS_DIR);
  check(!dirs.empty() && std::filesystem::weakly_canonical(dirs.front()) == expected,
        "shipped graphs found under the installed prefix");
  std::printf("texgraph %s, graphs in %s\n", texgraph::version(), dirs.empty() ? "?" : dirs.front().c_str());
  return failures == 0 ? 0 : 1;
}
