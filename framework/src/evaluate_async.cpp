#include "evaluate_async.h"

#include <condition_variable>
#include <deque>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <variant>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// Events from the evaluation's threads, waiting for the calling thread. Progress is coalesced: only the
// latest fraction of a node waits, at the place of its first undelivered report.
class EventQueue {
 public:
  struct Progress {
    std::string node;
  };
  using Item = std::variant<NodeEvent, Progress>;

  void push_event(NodeEvent e) {
    {
      std::lock_guard lock(mutex_);
      items_.emplace_back(std::move(e));
    }
    wake_.notify_one();
  }
  void push_progress(const std::string& node, double fraction) {
    {
      std::lock_guard lock(mutex_);
      auto [it, fresh] = fractions_.insert_or_assign(node, fraction);
      if (fresh) items_.emplace_back(Progress{node});
    }
    wake_.notify_one();
  }
  void finish() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_one();
  }
  // Calls the callbacks for everything queued, on this thread, until finish() and an empty queue. The
  // host's token, polled here, reaches the evaluation through `stop`.
  void deliver(const EvalOptions& options, CancelToken& stop) {
    std::unique_lock lock(mutex_);
    for (;;) {
      while (!wake_.wait_for(lock, std::chrono::milliseconds(20), [&] { return done_ || !items_.empty(); }))
        if (options.cancel && options.cancel->cancelled()) stop.cancel();
      if (items_.empty()) return;
      Item item = std::move(items_.front());
      items_.pop_front();
      double fraction = 0;
      if (auto* p = std::get_if<Progress>(&item)) {
        fraction = fractions_.at(p->node);
        fractions_.erase(p->node);
      }
      lock.unlock();  // the callbacks may take their time; the evaluation goes on meanwhile
      if (auto* e = std::get_if<NodeEvent>(&item)) {
        if (options.on_node) options.on_node(*e);
      } else if (options.progress) {
        options.progress(std::get<Progress>(item).node, fraction);
      }
      lock.lock();
    }
  }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Item> items_;
  std::map<std::string, double> fractions_;
  bool done_ = false;
};

}  // namespace

EvalResult evaluate_delivering_callbacks(Evaluator& evaluator, const ResolvedGraph& graph,
                                         const EvalOptions& options) {
  EventQueue queue;
  CancelToken stop;
  EvalOptions inner = options;
  inner.callbacks_on_calling_thread = false;
  inner.cancel = &stop;
  if (options.progress)
    inner.progress = [&queue](const std::string& node, double f) { queue.push_progress(node, f); };
  if (options.on_node) inner.on_node = [&queue](const NodeEvent& e) { queue.push_event(e); };
  std::optional<EvalResult> result;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      result = evaluator.evaluate(graph, inner);
    } catch (...) {
      error = std::current_exception();
    }
    queue.finish();
  });
  try {
    queue.deliver(options, stop);
  } catch (...) {  // a callback threw: stop the evaluation, then let the host have its exception
    stop.cancel();
    worker.join();
    throw;
  }
  worker.join();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

struct PendingEvaluation::State {
  std::shared_ptr<CancelToken> token = std::make_shared<CancelToken>();
  std::future<EvalResult> future;
};

PendingEvaluation Evaluator::evaluate_async(ResolvedGraph graph, EvalOptions options) {
  if (options.cancel)
    throw std::invalid_argument(
        "evaluate_async: the evaluation has its own token (PendingEvaluation::cancel)");
  if (options.callbacks_on_calling_thread)
    throw std::invalid_argument("evaluate_async: callbacks_on_calling_thread needs a caller that waits");
  auto state = std::make_unique<PendingEvaluation::State>();
  options.cancel = state->token.get();
  state->future =
      std::async(std::launch::async, [this, graph = std::move(graph), options = std::move(options),
                                      token = state->token] { return evaluate(graph, options); });
  return PendingEvaluation(std::move(state));
}

PendingEvaluation::PendingEvaluation(std::unique_ptr<State> state) : state_(std::move(state)) {}
PendingEvaluation::PendingEvaluation(PendingEvaluation&&) noexcept = default;
PendingEvaluation& PendingEvaluation::operator=(PendingEvaluation&&) noexcept = default;

PendingEvaluation::~PendingEvaluation() {
  if (!state_ || !state_->future.valid()) return;
  state_->token->cancel();
  state_->future.wait();
}

EvalResult PendingEvaluation::get() {
  if (!state_) throw std::future_error(std::future_errc::no_state);
  return state_->future.get();
}

bool PendingEvaluation::ready() const { return wait_for(std::chrono::milliseconds(0)); }

bool PendingEvaluation::wait_for(std::chrono::milliseconds timeout) const {
  if (!state_) throw std::future_error(std::future_errc::no_state);
  return state_->future.wait_for(timeout) == std::future_status::ready;
}

void PendingEvaluation::cancel() {
  if (state_) state_->token->cancel();
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
