#pragma once
// Nodes being computed right now by some evaluation of one Evaluator, by cache key. A concurrent
// evaluation that needs the same work (the same key) waits for that result instead of computing it
// again. The owner's cancellation hands the work to a waiter, which computes it itself; the owner's
// failure is every waiter's failure.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "texgraph/evaluate.h"
#include "texgraph/hash.h"

TEXGRAPH_BEGIN_NAMESPACE

class InFlightTable {
 public:
  // One node's compute, shared by its owner and any number of waiters.
  class Work {
   public:
    enum class Outcome { Running, Done, Failed, Abandoned };
    // What a waiter gets once the owner is done: the node's outputs and the warnings its compute gave.
    struct Result {
      Outcome outcome = Outcome::Running;
      std::map<std::string, ValuePtr> values;
      std::vector<Warning> warnings;
      std::exception_ptr error;  // Failed: what compute threw
    };
    // Waits for the owner. `stop` is polled while waiting (every 20 ms); true from it returns a
    // Running result.
    template <class Stop>
    Result wait(Stop stop) {
      std::unique_lock lock(mutex_);
      while (!done_.wait_for(lock, kPoll, [&] { return result_.outcome != Outcome::Running; }))
        if (stop()) return {};
      return result_;
    }

   private:
    friend class InFlightTable;
    static constexpr auto kPoll = std::chrono::milliseconds(20);
    std::mutex mutex_;
    std::condition_variable done_;
    Result result_;
  };

  struct Claim {
    std::shared_ptr<Work> work;
    bool owner = false;  // true: the caller computes and must call finish(); false: it may wait()
  };
  Claim claim(const Hash128& key);
  // The owner's outcome (Done, Failed or Abandoned), given to the waiters; the key is free again.
  void finish(const Hash128& key, const std::shared_ptr<Work>& work, Work::Result result);

 private:
  struct KeyHash {
    size_t operator()(const Hash128& h) const { return size_t(h.lo ^ (h.hi * 31)); }
  };
  std::mutex mutex_;
  std::unordered_map<Hash128, std::shared_ptr<Work>, KeyHash> running_;
};

TEXGRAPH_END_NAMESPACE  // namespace texgraph
