// api_dump_image GRAPH NODE: evaluates NODE of a graph file in memory through the C++ API and prints
// its image as JSON {"width", "height", "channels", "role", "pixels": [row-major, interleaved]} with
// every float exactly (9 significant digits). The Python tests compare the module's arrays with it.
#include <texgraph/texgraph.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: api_dump_image GRAPH NODE\n");
    return 2;
  }
  try {
    auto graph = texgraph::Graph::load_file(argv[1]);
    graph.set_outputs({argv[2]});
    texgraph::CacheOptions cache;
    cache.use_disk = false;
    texgraph::Evaluator evaluator(cache);
    auto result =
        evaluator.evaluate(graph.resolve(std::filesystem::temp_directory_path() / "texgraph-dump-out"));
    auto image = std::dynamic_pointer_cast<const texgraph::Image>(result.value(argv[2]));
    if (!image) {
      std::fprintf(stderr, "api_dump_image: node '%s' did not produce an image\n", argv[2]);
      return 1;
    }
    const auto& b = image->first();
    std::printf("{\"width\": %d, \"height\": %d, \"channels\": %d, \"role\": \"%s\", \"pixels\": [", b.width,
                b.height, b.channels, image->role == texgraph::ImageRole::Color ? "color" : "data");
    for (size_t i = 0; i < b.pixels.size(); ++i) std::printf("%s%.9g", i ? ", " : "", double(b.pixels[i]));
    std::printf("]}\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "api_dump_image: %s\n", e.what());
    return 1;
  }
  return 0;
}
