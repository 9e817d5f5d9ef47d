#include "image/histogram_shard.h"

#include <fmt/format.h>
#include <zlib.h>

#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {
constexpr uint64_t kPartialMagic = 0x32747261706d6874ull;  // "thmpart2"
constexpr uint64_t kMaxRawBytes = uint64_t(1) << 40;
__extension__ typedef unsigned __int128 u128;
}  // namespace

TimeRange shard_time_range(size_t count, size_t k, size_t n) {
  if (n == 0 || k >= n) throw std::invalid_argument(fmt::format("shard {} of {} does not exist", k, n));
  // In 128 bits: count * k must not wrap for any count a stream can have.
  return {size_t(u128(count) * k / n), size_t(u128(count) * (k + 1) / n)};
}

// The sums are mostly zero (texels no contact reached) and 16 bytes each: deflated at the fastest level
// they shrink by orders of magnitude, which is what a shard costs to write, hash and read back.
bool HistogramPartial::serialize(std::ostream& out) const {
  std::ostringstream raw;
  acc_.serialize(raw);
  const std::string bytes = raw.str();
  uLongf packed_size = compressBound(uLong(bytes.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size,
                reinterpret_cast<const Bytef*>(bytes.data()), uLong(bytes.size()), 1) != Z_OK)
    return false;
  io::write_u64(out, kPartialMagic);
  io::write_u64(out, contacts_);
  io::write_u64(out, bytes.size());
  io::write_u64(out, packed_size);
  io::write_bytes(out, packed.data(), packed_size);
  return bool(out);
}

std::string HistogramPartial::summary() const {
  return fmt::format("partial histogram {}x{}, {} contacts", acc_.params().width, acc_.params().height,
                     contacts_);
}

std::shared_ptr<const HistogramPartial> HistogramPartial::read_partial(std::istream& in, bool to_end,
                                                                       uint64_t memory_budget) {
  if (io::read_u64(in) != kPartialMagic) throw std::runtime_error("not a partial histogram");
  const uint64_t contacts = io::read_u64(in), raw_size = io::read_u64(in), packed_size = io::read_u64(in);
  if (raw_size > kMaxRawBytes || packed_size > compressBound(uLong(raw_size)))
    throw std::runtime_error("malformed partial histogram: implausible sizes");
  std::string packed(packed_size, '\0');
  io::read_bytes(in, packed.data(), packed.size());
  if (to_end && in.peek() != std::char_traits<char>::eof())
    throw std::runtime_error("bytes after the partial histogram");
  std::string bytes(raw_size, '\0');
  uLongf got = uLongf(raw_size);
  if (uncompress(reinterpret_cast<Bytef*>(bytes.data()), &got, reinterpret_cast<const Bytef*>(packed.data()),
                 uLong(packed.size())) != Z_OK ||
      got != raw_size)
    throw std::runtime_error("corrupt partial histogram: its sums do not inflate");
  std::istringstream raw(bytes);
  auto acc = HistogramAccumulator::read(raw, memory_budget);
  if (raw.peek() != std::char_traits<char>::eof()) throw std::runtime_error("bytes after the histogram sums");
  return std::make_shared<HistogramPartial>(std::move(acc), size_t(contacts));
}

TEXGRAPH_REGISTER_VALUE("histogram_partial",
                        [](std::istream& in) -> ValuePtr { return HistogramPartial::read_partial(in); });

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
