#pragma once
// Two cache levels keyed by content hash: an in-process LRU of values under a byte budget, and a
// persistent folder shared by runs and processes. Disk entries are written atomically and checksummed;
// a corrupt or truncated entry is deleted and reported as a miss, never trusted.
#include <filesystem>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>

#include "texgraph/cache_options.h"
#include "texgraph/hash.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_NAMESPACE

// Exported (TEXGRAPH_API) for texgraph's tools (tests/reliability/cache_check); not installed.
class TEXGRAPH_API Cache {
 public:
  explicit Cache(CacheOptions options);

  ValuePtr memory_get(const Hash128& key);
  void memory_put(const Hash128& key, ValuePtr value);
  void memory_erase(const Hash128& key);
  uint64_t memory_bytes() const;

  bool disk_enabled() const { return options_.use_disk; }
  bool disk_contains(const Hash128& key) const;
  // nullptr if absent; if corrupt, the entry is removed and `problem` says why.
  ValuePtr disk_load(const Hash128& key, std::string* problem = nullptr);
  // Returns false if the value type cannot be serialized or the write failed (the run goes on).
  bool disk_store(const Hash128& key, const Value& value);
  // Removes least-recently-used entries until the folder is under its budget.
  void disk_evict();
  std::filesystem::path entry_path(const Hash128& key) const;
  const CacheOptions& options() const { return options_; }

 private:
  CacheOptions options_;
  mutable std::mutex mutex_;
  struct Entry {
    Hash128 key;
    ValuePtr value;
    size_t bytes;
  };
  struct KeyHash {
    size_t operator()(const Hash128& h) const { return size_t(h.lo ^ (h.hi * 31)); }
  };
  std::list<Entry> lru_;  // front = most recent
  std::unordered_map<Hash128, std::list<Entry>::iterator, KeyHash> index_;
  uint64_t memory_bytes_ = 0;
};

TEXGRAPH_END_NAMESPACE  // namespace texgraph
