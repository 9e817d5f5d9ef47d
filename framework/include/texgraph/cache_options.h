#pragma once
// Where and how much the cache of an Evaluator keeps (see cache.h for the two levels).
#include <cstdint>
#include <filesystem>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

struct CacheOptions {
  bool use_disk = true;
  std::filesystem::path disk_dir{};          // empty = default_cache_dir()
  uint64_t disk_budget_bytes = 20ull << 30;  // LRU eviction above this
  uint64_t memory_budget_bytes = 0;          // 0 = a quarter of physical memory
};

// $XDG_CACHE_HOME/texgraph, else ~/.cache/texgraph, else a folder in the system's temporary folder.
std::filesystem::path default_cache_dir();

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
