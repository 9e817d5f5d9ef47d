#include "info.h"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "texgraph/json_value.h"
#include "texgraph/texgraph.h"

namespace graphrun {

int print_scene_info(const std::string& scene, bool as_json) {
  const nlohmann::json graph = {{"texgraph", 1},
                                {"nodes",
                                 {{"scene", {{"type", "scene.load"}, {"params", {{"source", scene}}}}},
                                  {"info", {{"type", "scene.info"}, {"inputs", {{"scene", "scene"}}}}}}},
                                {"outputs", {"info"}}};
  try {
    // A path on the command line is relative to where the user typed it.
    const texgraph::Graph g =
        texgraph::Graph::load_string(graph.dump(), std::filesystem::current_path(), "--info");
    const auto resolved = g.resolve(std::filesystem::temp_directory_path(), false);
    texgraph::CacheOptions cache;
    cache.use_disk = false;
    texgraph::Evaluator evaluator(cache);
    const auto result = evaluator.evaluate(resolved, {});
    const auto info =
        std::dynamic_pointer_cast<const texgraph::JsonValue>(result.values.at("info").at("info"));
    if (!info) throw std::runtime_error("scene.info gave no JSON");
    if (as_json) {
      nlohmann::json doc = info->doc;
      doc.erase("text");
      std::printf("%s\n", doc.dump(2).c_str());
    } else {
      std::printf("%s", info->doc["text"].get<std::string>().c_str());
    }
    return 0;
  } catch (const texgraph::GraphError& e) {
    std::fprintf(stderr, "graphrun: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graphrun: error: %s\n", e.what());
    return 3;
  }
}

}  // namespace graphrun
