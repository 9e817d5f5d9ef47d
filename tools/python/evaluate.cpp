// Evaluator.evaluate from Python. The graph runs on a helper thread with the GIL released, while the
// calling thread waits, forwards progress and node events to the Python callbacks (so they run on the
// caller's thread, as UI toolkits in Maya, Houdini and Blender require), and turns Ctrl-C into a
// cancellation.
#include "evaluate.h"

#include <pybind11/stl.h>

#include <chrono>
#include <future>
#include <mutex>
#include <optional>
#include <thread>

#include "convert.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace {

// What the evaluation's threads reported, in order, for the calling thread. Progress is coalesced: a
// node's latest fraction waits at the place of its first undelivered report.
struct CallbackQueue {
  struct Item {
    std::string node;
    double fraction = 0;
    std::optional<NodeEvent> event;  // empty: progress
  };
  std::mutex mutex;
  std::vector<Item> items;
  void put_progress(const std::string& node, double f) {
    std::lock_guard lock(mutex);
    for (auto& i : items)
      if (!i.event && i.node == node) {
        i.fraction = f;
        return;
      }
    items.push_back({node, f, std::nullopt});
  }
  void put_event(const NodeEvent& e) {
    std::lock_guard lock(mutex);
    items.push_back({e.node, 0, e});
  }
  std::vector<Item> take() {
    std::lock_guard lock(mutex);
    return std::exchange(items, {});
  }
};

py::dict event_dict(const NodeEvent& e) {
  py::dict d;
  d["kind"] = e.kind == NodeEvent::Kind::Started ? "started" : "finished";
  d["node"] = e.node;
  d["type"] = e.type;
  d["seconds"] = e.seconds;
  d["computed"] = e.computed;
  d["source"] = e.source;
  return d;
}

}  // namespace

EvalResult evaluate_from_python(Evaluator& evaluator, const ResolvedGraph& graph, EvalOptions options,
                                const py::object& progress, const py::object& on_node,
                                const CancelToken* cancel) {
  CancelToken internal;  // cancelled by the caller's token, Ctrl-C, or a failing callback
  options.cancel = &internal;
  auto queue = std::make_shared<CallbackQueue>();
  if (!progress.is_none())
    options.progress = [queue](const std::string& node, double f) { queue->put_progress(node, f); };
  if (!on_node.is_none()) options.on_node = [queue](const NodeEvent& e) { queue->put_event(e); };
  const bool callbacks = !progress.is_none() || !on_node.is_none();

  std::optional<py::error_already_set> python_error;  // raised on this thread while waiting
  auto deliver = [&] {
    for (auto& item : queue->take()) {
      if (python_error) return;
      try {
        if (item.event)
          on_node(event_dict(*item.event));
        else
          progress(item.node, item.fraction);
      } catch (py::error_already_set& e) {
        python_error.emplace(std::move(e));
        internal.cancel();
      }
    }
  };

  std::packaged_task<EvalResult()> task([&] { return evaluator.evaluate(graph, options); });
  auto done = task.get_future();
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      if (cancel && cancel->cancelled()) internal.cancel();
      py::gil_scoped_acquire gil;
      if (!python_error && PyErr_CheckSignals() != 0) {  // Ctrl-C (main thread only)
        python_error.emplace();
        internal.cancel();
      }
      if (callbacks) deliver();
    }
    worker.join();
  }
  if (callbacks) deliver();
  if (python_error) {
    try {
      done.get();
    } catch (...) {  // the cancellation this error caused
    }
    throw std::move(*python_error);
  }
  return done.get();
}

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
