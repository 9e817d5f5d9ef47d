// ContactMemo: a second consumer of a stream of every sampled time gets the chunks the first one got,
// computed once while they fit in the bound and streamed again beyond it; the same either way.
#include "proximity/contact_memo.h"

#include <gtest/gtest.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <sstream>
#include <stdexcept>
#include <string>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {
namespace {

// Contacts made up from the time and the point: 1 + t % 5 points at time t, each linked to the same
// point at the time before.
class CountingSource final : public ChunkSource {
 public:
  mutable std::atomic<size_t> computed{0};  // times computed, over all calls
  size_t time_count() const override { return 200; }
  float threshold() const override { return 1.f; }
  void compute(size_t t0, size_t t1, ChunkContacts& out) const override {
    for (size_t t = t0; t < t1; ++t) {
      out.run_begin.push_back(out.records.size());
      for (uint32_t k = 0; k <= t % 5; ++k) {
        ContactRecord r{};
        r.uv = {0.001f * float(t), 0.1f * float(k)};
        r.time = float(t);
        r.point_id = k;
        r.distance = 0.01f * float(k);
        r.previous = -1;
        out.records.push_back(r);
      }
    }
    out.run_begin.push_back(out.records.size());
    computed += t1 - t0;
  }
  CountingSource() {
    chunk_times = 7;
    island = &islands;
  }
  std::vector<uint32_t> islands = {0};
};

// Every chunk a sink receives, as bytes (its serialized contacts and its first own entry).
std::string streamed(const ContactMemo& memo, const ChunkSource& source) {
  std::ostringstream out;
  memo.stream_all(source,
                  [&](const Contacts& chunk, size_t first) {
                    chunk.serialize(out);
                    out << '|' << first << '|';
                  },
                  {});
  return out.str();
}

std::string direct(const ChunkSource& source) {
  std::ostringstream out;
  stream_contacts(source, 0, source.time_count(),
                  [&](const Contacts& chunk, size_t first) {
                    chunk.serialize(out);
                    out << '|' << first << '|';
                  },
                  {});
  return out.str();
}

TEST(ContactMemo, ASecondStreamReplaysTheChunksWithoutComputingThem) {
  CountingSource source;
  const std::string want = direct(source);
  ASSERT_EQ(source.computed, 200u);
  ContactMemo memo(size_t(64) << 20);
  EXPECT_EQ(streamed(memo, source), want);
  EXPECT_EQ(source.computed, 400u);
  EXPECT_GT(memo.byte_size(), 0u);
  EXPECT_EQ(streamed(memo, source), want);
  EXPECT_EQ(source.computed, 400u) << "the second stream computed contacts again";
}

TEST(ContactMemo, TheJoinedChunksAreTheCollectedList) {
  CountingSource source;
  std::ostringstream want, got;
  collect_contacts(source, {})->serialize(want);
  ContactMemo memo(size_t(64) << 20);
  EXPECT_EQ(memo.joined(source.threshold()), nullptr) << "nothing streamed yet";
  streamed(memo, source);
  auto all = memo.joined(source.threshold());
  ASSERT_NE(all, nullptr);
  all->serialize(got);
  EXPECT_EQ(got.str(), want.str());
}

TEST(ContactMemo, BeyondTheBoundEveryStreamComputesAndKeepsNothing) {
  CountingSource source;
  const std::string want = direct(source);
  ContactMemo memo(4096);  // less than the chunks take
  EXPECT_EQ(streamed(memo, source), want);
  EXPECT_EQ(memo.byte_size(), 0u);
  EXPECT_EQ(streamed(memo, source), want);
  EXPECT_EQ(source.computed, 600u);
}

TEST(ContactMemo, ConcurrentConsumersGetTheSameChunksComputedOnce) {
  CountingSource source;
  const std::string want = direct(source);
  for (int threads : {1, 2, 4}) {
    source.computed = 0;
    ContactMemo memo(size_t(64) << 20);
    std::string got[3];
    tbb::task_arena(threads).execute([&] {
      tbb::parallel_invoke([&] { got[0] = streamed(memo, source); }, [&] { got[1] = streamed(memo, source); },
                           [&] { got[2] = streamed(memo, source); });
    });
    for (const std::string& g : got) EXPECT_EQ(g, want) << threads << " threads";
    EXPECT_EQ(source.computed, 200u) << threads << " threads";
  }
}

TEST(ContactMemo, AStreamCancelledByItsConsumerLeavesTheNextOneWhole) {
  CountingSource source;
  const std::string want = direct(source);
  ContactMemo memo(size_t(64) << 20);
  size_t seen = 0;
  EXPECT_THROW(memo.stream_all(source,
                               [&](const Contacts&, size_t) {
                                 if (++seen == 3) throw std::runtime_error("cancelled");
                               },
                               {}),
               std::runtime_error);
  EXPECT_EQ(streamed(memo, source), want);
  EXPECT_EQ(streamed(memo, source), want);
}

}  // namespace
}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
