#pragma once
// graphrun --watch: one process keeps the evaluator (and so every value) in memory and re-evaluates when
// the graph file, a file a node reads, or the --set-file changes (inotify), printing what recomputed.
#include <functional>
#include <string>

#include "load.h"
#include "texgraph/texgraph.h"

namespace graphrun {

struct WatchOutput {
  bool report = false;  // rewrite <out>/report/ after every evaluation (the page reloads itself)
  std::function<void(const texgraph::EvalResult&)> on_result;  // --stats, --stats-json after every evaluation
  bool quiet = false, verbose = false;
};

// Runs until `cancel` is set (Ctrl-C); returns graphrun's exit code (130). Errors in the graph or in a
// node are printed and the session keeps watching for the fix.
int run_watch(const GraphRequest& request, texgraph::Evaluator& evaluator,
              const texgraph::EvalOptions& options, const WatchOutput& output, texgraph::CancelToken& cancel);

}  // namespace graphrun
