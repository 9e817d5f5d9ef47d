// Finding the graphs shipped with the runtime: $TEXGRAPH_GRAPHS_DIR, then next to the library
// (<prefix>/lib/libtexgraph.so -> <prefix>/share/texgraph/graphs, so an install is relocatable; the build
// tree has the same layout). Never the source tree the library was built from.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "texgraph/graph.h"

TEXGRAPH_BEGIN_NAMESPACE

static std::filesystem::path this_library_path() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_library_path), &info) && info.dli_fname)
    return std::filesystem::weakly_canonical(info.dli_fname);
  return {};
}

std::vector<std::filesystem::path> shipped_graph_dirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("TEXGRAPH_GRAPHS_DIR"); env && *env) dirs.emplace_back(env);
  auto lib = this_library_path();
  if (!lib.empty()) {
    // <prefix>/lib/libtexgraph.so, or <prefix>/lib/<triplet>/libtexgraph.so (GNUInstallDirs with /usr).
    auto dir = lib.parent_path();
    for (int up = 0; up < 2 && dir != dir.parent_path(); ++up) {
      dir = dir.parent_path();
      auto d = dir / "share" / "texgraph" / "graphs";
      if (std::filesystem::is_directory(d)) {
        dirs.push_back(d);
        break;
      }
    }
  }
  return dirs;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
