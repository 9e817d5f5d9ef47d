#pragma once
// Content hashing for cache keys (a Merkle chain over node type, version, params and input keys)
// and checksums of cache entries. 128 bits so accidental collisions are out of the question.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "texgraph/hash128.h"

TEXGRAPH_BEGIN_NAMESPACE

// Streaming hasher. Word-at-a-time so checksumming a 64 MiB cache entry runs near memory speed.
// Exported (TEXGRAPH_API) for graphrun; not installed: no ABI promise.
class TEXGRAPH_API Hasher {
 public:
  explicit Hasher(uint64_t seed = 0x9E3779B97F4A7C15ull);
  Hasher& bytes(const void* data, size_t n);
  Hasher& str(std::string_view s);  // length-prefixed, so ("ab","c") != ("a","bc")
  Hasher& u64(uint64_t v);
  Hasher& hash(const Hash128& h);
  Hash128 finish() const;

 private:
  uint64_t a_, b_, c_, d_;
  uint64_t total_ = 0;
  unsigned char tail_[32];
  size_t tail_len_ = 0;
  void block(const unsigned char* p);
};

TEXGRAPH_API Hash128 hash_bytes(const void* data, size_t n);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
