// Shards of the sampled times and the partial sums' binary form.
#include <gtest/gtest.h>

#include <sstream>

#include "image/histogram_shard.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {
namespace {

// Every time in exactly one shard, shards contiguous and in order, sizes within one of each other: checked
// by counting, for every count and split up to a size a hand check covers.
TEST(ShardTimeRange, EveryTimeInExactlyOneContiguousShard) {
  for (size_t count = 0; count <= 40; ++count)
    for (size_t n = 1; n <= 12; ++n) {
      std::vector<int> hits(count, 0);
      size_t expected_begin = 0, smallest = SIZE_MAX, largest = 0;
      for (size_t k = 0; k < n; ++k) {
        const TimeRange r = shard_time_range(count, k, n);
        EXPECT_EQ(r.begin, expected_begin) << count << " " << k << "/" << n;
        ASSERT_LE(r.end, count);
        for (size_t t = r.begin; t < r.end; ++t) ++hits[t];
        expected_begin = r.end;
        smallest = std::min(smallest, r.end - r.begin);
        largest = std::max(largest, r.end - r.begin);
      }
      EXPECT_EQ(expected_begin, count);
      for (size_t t = 0; t < count; ++t)
        EXPECT_EQ(hits[t], 1) << "time " << t << " of " << count << ", n " << n;
      EXPECT_LE(largest - smallest, 1u);
    }
}

TEST(ShardTimeRange, HandValuesAndHugeCounts) {
  // 10 times in 4 shards: floor(10k/4) = 0, 2, 5, 7, 10.
  EXPECT_EQ(shard_time_range(10, 0, 4).end, 2u);
  EXPECT_EQ(shard_time_range(10, 1, 4).end, 5u);
  EXPECT_EQ(shard_time_range(10, 2, 4).end, 7u);
  EXPECT_EQ(shard_time_range(10, 3, 4).end, 10u);
  // count * k beyond 64 bits does not wrap.
  const size_t huge = SIZE_MAX / 2;
  EXPECT_EQ(shard_time_range(huge, 6, 7).end, huge);
  EXPECT_GT(shard_time_range(huge, 6, 7).begin, huge / 7 * 5);
  EXPECT_THROW(shard_time_range(10, 4, 4), std::invalid_argument);
  EXPECT_THROW(shard_time_range(10, 0, 0), std::invalid_argument);
}

TEST(HistogramPartial, RoundTripsAndRefusesTruncatedOrPaddedData) {
  HistogramParams p;
  p.width = 4, p.height = 3;
  HistogramAccumulator acc(p);
  Contacts c;
  c.resize(3);
  c.uv = {{0.1f, 0.1f}, {0.9f, 0.9f}, {0.9f, 0.9f}};
  acc.add(c);
  std::stringstream wire;
  HistogramPartial(std::move(acc), 3).serialize(wire);
  const std::string bytes = wire.str();
  std::istringstream whole(bytes);
  auto back = HistogramPartial::read_partial(whole, true);
  EXPECT_EQ(back->contacts(), 3u);
  const HistogramResult r = back->accumulator().result();
  ASSERT_EQ(r.image.size(), 1u);
  // (0.1, 0.1): x 0, row 2 (v near the bottom); (0.9, 0.9) twice: x 3, row 0.
  EXPECT_EQ(r.image[0].buffer.pixels[2 * 4 + 0], 1.f);
  EXPECT_EQ(r.image[0].buffer.pixels[0 * 4 + 3], 2.f);
  for (size_t cut : {size_t(0), size_t(7), bytes.size() / 2, bytes.size() - 1}) {
    std::istringstream part(bytes.substr(0, cut));
    EXPECT_THROW(HistogramPartial::read_partial(part, true), std::runtime_error) << "cut at " << cut;
  }
  std::istringstream padded(bytes + "x");
  EXPECT_THROW(HistogramPartial::read_partial(padded, true), std::runtime_error);
}

}  // namespace
}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
