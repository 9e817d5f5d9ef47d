#include "image/histogram_shard.h"

#include <fmt/format.h>

#include <istream>
#include <ostream>
#include <stdexcept>

namespace texgraph::imaging {

namespace {
constexpr uint64_t kPartialMagic = 0x31747261706d6874ull;  // "thmpart1"
__extension__ typedef unsigned __int128 u128;
}  // namespace

TimeRange shard_time_range(size_t count, size_t k, size_t n) {
  if (n == 0 || k >= n) throw std::invalid_argument(fmt::format("shard {} of {} does not exist", k, n));
  // In 128 bits: count * k must not wrap for any count a stream can have.
  return {size_t(u128(count) * k / n), size_t(u128(count) * (k + 1) / n)};
}

bool HistogramPartial::serialize(std::ostream& out) const {
  io::write_u64(out, kPartialMagic);
  io::write_u64(out, contacts_);
  acc_.serialize(out);
  return bool(out);
}

std::string HistogramPartial::summary() const {
  return fmt::format("partial histogram {}x{}, {} contacts", acc_.params().width, acc_.params().height,
                     contacts_);
}

std::shared_ptr<const HistogramPartial> HistogramPartial::read_partial(std::istream& in, bool to_end,
                                                                       uint64_t memory_budget) {
  if (io::read_u64(in) != kPartialMagic) throw std::runtime_error("not a partial histogram");
  const uint64_t contacts = io::read_u64(in);
  auto acc = HistogramAccumulator::read(in, memory_budget);
  if (to_end && in.peek() != std::char_traits<char>::eof()) throw std::runtime_error("bytes after the partial histogram");
  return std::make_shared<HistogramPartial>(std::move(acc), size_t(contacts));
}

TEXGRAPH_REGISTER_VALUE("histogram_partial",
                        [](std::istream& in) -> ValuePtr { return HistogramPartial::read_partial(in); });

}  // namespace texgraph::imaging
