#pragma once
// A histogram accumulated over one shard of a stream's sampled times, as a value: what a sharded run
// hands to the run that merges the shards (the exact sums, not the rounded image).
#include <cstddef>
#include <iosfwd>
#include <string>

#include "image/histogram.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// The sampled times [begin, end) of shard k of n over `count` times: contiguous, in order, and every
// time in exactly one shard for any n (shards may be empty when n > count).
struct TimeRange {
  size_t begin = 0, end = 0;
};
// Throws std::invalid_argument unless 0 <= k < n.
TimeRange shard_time_range(size_t count, size_t k, size_t n);

class HistogramPartial final : public Value {
 public:
  HistogramPartial(HistogramAccumulator acc, size_t contacts) : acc_(std::move(acc)), contacts_(contacts) {}
  const HistogramAccumulator& accumulator() const { return acc_; }
  size_t contacts() const { return contacts_; }  // contacts summed into it

  std::string type_name() const override { return "histogram_partial"; }
  size_t byte_size() const override { return acc_.byte_size() + sizeof(*this); }
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  // Throws std::runtime_error on malformed or truncated data (and, with `to_end`, on bytes after it).
  static std::shared_ptr<const HistogramPartial> read_partial(std::istream& in, bool to_end = false,
                                                              uint64_t memory_budget = UINT64_MAX);

 private:
  HistogramAccumulator acc_;
  size_t contacts_ = 0;
};

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
