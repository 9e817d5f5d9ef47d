#pragma once
// A 128-bit content hash: cache keys (docs/architecture.md) and checksums of cache entries. Public because
// ResolvedNode carries its key; the hasher that makes one (hash.h) is the runtime's.
#include <cstdint>
#include <string>
#include <string_view>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

struct Hash128 {
  uint64_t lo = 0, hi = 0;
  bool operator==(const Hash128&) const = default;
  std::string hex() const;  // 32 lowercase hex digits
  static bool from_hex(std::string_view s, Hash128& out);
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
