// libFuzzer target: --set assignments from bytes (Graph::parse_set_value + set_assignment), one per
// line, on a graph with a parameter and a node param of every kind, then resolve().
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "texgraph/texgraph.h"

namespace {
const char* kGraph = R"({
  "texgraph": 1,
  "parameters": {
    "value": { "default": 1.5, "bind": ["k.value"] },
    "delay": { "default": 0, "bind": ["nap.ms"], "min": 0, "max": 1000 },
    "mode":  { "default": "data", "bind": ["grad.role"], "enum": ["data", "color"] },
    "size":  { "default": [8, 8], "bind": ["grad.resolution"] },
    "file":  { "default": "out.txt", "bind": ["w.path"] }
  },
  "nodes": {
    "k":    { "type": "const.number" },
    "nap":  { "type": "util.sleep", "inputs": { "in": "k" } },
    "w":    { "type": "util.write_number", "inputs": { "in": "nap" } },
    "grad": { "type": "util.gradient" },
    "r":    { "type": "util.read_number", "params": { "path": "/dev/null" } }
  },
  "outputs": ["w", "grad"]
})";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)texgraph::Graph::parse_set_value(text).dump();
  } catch (const texgraph::GraphError&) {
  }
  static const texgraph::Graph base =
      texgraph::Graph::load_string(kGraph, "/nonexistent-texgraph-fuzz", "set.json");
  texgraph::Graph g = base;
  std::istringstream lines(text);
  std::string line;
  for (int n = 0; n < 4 && std::getline(lines, line); ++n) {
    try {
      g.set_assignment(line);
    } catch (const texgraph::GraphError& e) {
      if (e.diagnostics().empty()) __builtin_trap();
    }
  }
  try {
    (void)g.resolve("/nonexistent-texgraph-fuzz/out");
  } catch (const texgraph::GraphError& e) {
    if (e.diagnostics().empty()) __builtin_trap();
  }
  return 0;
}
