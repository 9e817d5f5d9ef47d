#pragma once
// graphrun --report: an HTML page under <out>/report/ that shows a run, and opens from file:// with no
// network. The page's data goes into script files (data.js, model.js) rather than JSON, because a page
// opened from file:// may not fetch() files beside it; the 3D view is @google/model-viewer, copied in.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace graphrun {

// Every node the graph's outputs depend on: what a report shows and what a watch session keeps in memory.
std::vector<std::string> nodes_needed_by_outputs(const texgraph::ResolvedGraph& graph);

struct RunInfo {
  std::string graph_file;
  std::vector<std::string> sets;  // --set assignments and --set-file, as given
  int threads = 0;
  bool watch = false;  // the page reloads itself when a new evaluation is written
};

// The folder holding model-viewer-umd.min.js: $TEXGRAPH_MODEL_VIEWER_DIR, the share/texgraph/report folder
// of an installed graphrun, the copy found when this graphrun was built, or npm's global packages.
std::optional<std::filesystem::path> find_model_viewer();

class ReportWriter {
 public:
  explicit ReportWriter(std::filesystem::path out_dir);
  // Writes (or rewrites) <out>/report/: index.html last, so a reader never sees a half report.
  // Thumbnails of values unchanged since the previous write are kept. Returns the page's path.
  std::filesystem::path write(const texgraph::Graph& graph, const texgraph::ResolvedGraph& resolved,
                              const texgraph::EvalResult& result, const RunInfo& info);

 private:
  struct ThumbEntry {
    const texgraph::Value* value = nullptr;  // identity of the value the thumbnail shows
    texgraph::ValuePtr keep;                 // holds it so the address is not reused
    texgraph::json meta;
  };
  std::filesystem::path dir_;
  std::map<std::string, ThumbEntry> thumbs_;  // file name -> entry
  const texgraph::Value* heat_value_ = nullptr;
  texgraph::ValuePtr heat_keep_;
  std::string heat_script_;
  int generation_ = 0;
};

}  // namespace graphrun
