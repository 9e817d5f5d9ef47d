#include "texgraph/hash.h"

#include <cstring>

TEXGRAPH_BEGIN_NAMESPACE
namespace {
constexpr uint64_t kP1 = 0x9E3779B185EBCA87ull;
constexpr uint64_t kP2 = 0xC2B2AE3D27D4EB4Full;
constexpr uint64_t kP3 = 0x165667B19E3779F9ull;
constexpr uint64_t kP4 = 0x85EBCA77C2B2AE63ull;

inline uint64_t rotl(uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
inline uint64_t round(uint64_t acc, uint64_t input) {
  acc += input * kP2;
  acc = rotl(acc, 31);
  return acc * kP1;
}
inline uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= kP2;
  h ^= h >> 29;
  h *= kP3;
  h ^= h >> 32;
  return h;
}
inline uint64_t load64(const unsigned char* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}
}  // namespace

std::string Hash128::hex() const {
  static const char* digits = "0123456789abcdef";
  std::string s(32, '0');
  for (int i = 0; i < 16; ++i) {
    s[15 - i] = digits[(hi >> (4 * i)) & 15];
    s[31 - i] = digits[(lo >> (4 * i)) & 15];
  }
  return s;
}

bool Hash128::from_hex(std::string_view s, Hash128& out) {
  if (s.size() != 32) return false;
  uint64_t parts[2] = {0, 0};
  for (size_t i = 0; i < 32; ++i) {
    char c = s[i];
    int v = (c >= '0' && c <= '9') ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : -1;
    if (v < 0) return false;
    parts[i / 16] = (parts[i / 16] << 4) | uint64_t(v);
  }
  out.hi = parts[0];
  out.lo = parts[1];
  return true;
}

Hasher::Hasher(uint64_t seed) : a_(seed + kP1 + kP2), b_(seed + kP2), c_(seed), d_(seed - kP1) {}

void Hasher::block(const unsigned char* p) {
  a_ = round(a_, load64(p));
  b_ = round(b_, load64(p + 8));
  c_ = round(c_, load64(p + 16));
  d_ = round(d_, load64(p + 24));
}

Hasher& Hasher::bytes(const void* data, size_t n) {
  auto* p = static_cast<const unsigned char*>(data);
  total_ += n;
  if (tail_len_) {
    size_t take = std::min(n, sizeof(tail_) - tail_len_);
    std::memcpy(tail_ + tail_len_, p, take);
    tail_len_ += take;
    p += take;
    n -= take;
    if (tail_len_ < sizeof(tail_)) return *this;
    block(tail_);
    tail_len_ = 0;
  }
  while (n >= 32) {
    block(p);
    p += 32;
    n -= 32;
  }
  if (n) {
    std::memcpy(tail_, p, n);
    tail_len_ = n;
  }
  return *this;
}

Hasher& Hasher::str(std::string_view s) {
  u64(s.size());
  return bytes(s.data(), s.size());
}

Hasher& Hasher::u64(uint64_t v) { return bytes(&v, sizeof v); }

Hasher& Hasher::hash(const Hash128& h) {
  u64(h.lo);
  return u64(h.hi);
}

Hash128 Hasher::finish() const {
  uint64_t a = a_, b = b_, c = c_, d = d_;
  unsigned char buf[32] = {};
  std::memcpy(buf, tail_, tail_len_);
  buf[tail_len_] = 0x80;  // padding marker so trailing zeros change the hash
  a = round(a, load64(buf));
  b = round(b, load64(buf + 8));
  c = round(c, load64(buf + 16));
  d = round(d, load64(buf + 24));
  uint64_t h1 = rotl(a, 1) + rotl(b, 7) + rotl(c, 12) + rotl(d, 18) + total_ * kP4;
  uint64_t h2 = rotl(d, 1) ^ rotl(c, 7) ^ rotl(b, 12) ^ rotl(a, 18) ^ (total_ * kP3);
  Hash128 out;
  out.lo = mix(h1 ^ mix(h2));
  out.hi = mix(h2 + kP1 * out.lo);
  return out;
}

Hash128 hash_bytes(const void* data, size_t n) { return Hasher().bytes(data, n).finish(); }

TEXGRAPH_END_NAMESPACE  // namespace texgraph
