// libFuzzer target: a graph document from bytes, loaded and resolved (Graph::load_string + resolve).
// Any input may be refused with a GraphError; nothing may crash, hang, leak or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "texgraph/texgraph.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    texgraph::Graph g = texgraph::Graph::load_string(text, "/nonexistent-texgraph-fuzz", "fuzz.json");
    auto resolved = g.resolve("/nonexistent-texgraph-fuzz/out");
    // What graphrun and tools read from a resolved graph must be usable too.
    for (auto& id : resolved.topo_order) (void)resolved.nodes.at(id).params.dump();
  } catch (const texgraph::GraphError& e) {
    if (e.diagnostics().empty()) __builtin_trap();  // an error must say what is wrong
  }
  return 0;
}
