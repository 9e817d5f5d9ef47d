// cache_check DIR: loads every entry of a persistent cache folder through Cache::disk_load and
// reports the ones that do not load (corrupt, truncated, unknown type). Exit 0 only if all load.
// The interruption and multi-process tests call it after each run: "every entry loads or is absent".
#include <cstdio>
#include <filesystem>
#include <string>

#include "texgraph/cache.h"
#include "texgraph/texgraph.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 2) {
    std::fprintf(stderr, "usage: cache_check CACHE_DIR\n");
    return 2;
  }
  texgraph::CacheOptions options;
  options.disk_dir = argv[1];
  options.disk_budget_bytes = ~0ull;
  texgraph::Cache cache(options);
  size_t entries = 0, temporaries = 0, broken = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(fs::path(argv[1]) / "v1", ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    std::string name = it->path().filename().string();
    if (name.rfind('.', 0) == 0) {  // a killed writer's temporary: never read as an entry
      ++temporaries;
      continue;
    }
    texgraph::Hash128 key;
    if (it->path().extension() != ".tgc" || !texgraph::Hash128::from_hex(it->path().stem().string(), key) ||
        cache.entry_path(key) != it->path()) {
      std::printf("stray file %s\n", it->path().c_str());
      ++broken;
      continue;
    }
    ++entries;
    std::string problem;
    if (!cache.disk_load(key, &problem)) {
      std::printf("broken entry %s: %s\n", it->path().c_str(),
                  problem.empty() ? "vanished" : problem.c_str());
      ++broken;
    }
  }
  std::printf("cache_check: %zu entries, %zu broken, %zu temporaries\n", entries, broken, temporaries);
  return broken ? 1 : 0;
}
