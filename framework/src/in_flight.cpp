#include "in_flight.h"

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE

InFlightTable::Claim InFlightTable::claim(const Hash128& key) {
  std::lock_guard lock(mutex_);
  auto [it, fresh] = running_.try_emplace(key);
  if (fresh) it->second = std::make_shared<Work>();
  return {it->second, fresh};
}

void InFlightTable::finish(const Hash128& key, const std::shared_ptr<Work>& work, Work::Result result) {
  {
    std::lock_guard lock(mutex_);
    auto it = running_.find(key);
    if (it != running_.end() && it->second == work) running_.erase(it);
  }
  {
    std::lock_guard lock(work->mutex_);
    work->result_ = std::move(result);
  }
  work->done_.notify_all();
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
