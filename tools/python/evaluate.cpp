// Evaluator.evaluate from Python. The graph runs on a helper thread with the GIL released, while the
// calling thread waits, forwards progress to the Python callback (so it runs on the caller's thread,
// as UI toolkits in Maya, Houdini and Blender require), and turns Ctrl-C into a cancellation.
#include "evaluate.h"

#include <pybind11/stl.h>

#include <chrono>
#include <future>
#include <mutex>
#include <thread>

#include "convert.h"

namespace texgraph::python {

namespace {

struct ProgressQueue {
  std::mutex mutex;
  std::vector<std::pair<std::string, double>> latest;  // one entry per node, in first-report order
  void put(const std::string& node, double f) {
    std::lock_guard lock(mutex);
    for (auto& [n, v] : latest)
      if (n == node) {
        v = f;
        return;
      }
    latest.emplace_back(node, f);
  }
  std::vector<std::pair<std::string, double>> take() {
    std::lock_guard lock(mutex);
    return std::exchange(latest, {});
  }
};

}  // namespace

EvalResult evaluate_from_python(Evaluator& evaluator, const ResolvedGraph& graph, EvalOptions options,
                                const py::object& progress, const CancelToken* cancel) {
  CancelToken internal;  // cancelled by the caller's token, Ctrl-C, or a failing progress callback
  options.cancel = &internal;
  auto queue = std::make_shared<ProgressQueue>();
  if (!progress.is_none())
    options.progress = [queue](const std::string& node, double f) { queue->put(node, f); };

  std::optional<py::error_already_set> python_error;  // raised on this thread while waiting
  auto deliver = [&] {
    for (auto& [node, f] : queue->take()) {
      if (python_error) return;
      try {
        progress(node, f);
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
      if (!progress.is_none()) deliver();
    }
    worker.join();
  }
  if (!progress.is_none()) deliver();
  if (python_error) {
    try {
      done.get();
    } catch (...) {  // the cancellation this error caused
    }
    throw std::move(*python_error);
  }
  return done.get();
}

}  // namespace texgraph::python
