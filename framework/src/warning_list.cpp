#include "warning_list.h"

#include <algorithm>
#include <istream>
#include <ostream>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE

size_t WarningList::byte_size() const {
  size_t n = sizeof(*this);
  for (auto& w : warnings) n += w.node.size() + w.type.size() + w.message.size() + sizeof(Warning);
  return n;
}

bool WarningList::serialize(std::ostream& out) const {
  io::write_u64(out, warnings.size());
  for (auto& w : warnings) {
    io::write_string(out, w.node);
    io::write_string(out, w.type);
    io::write_string(out, w.message);
  }
  return true;
}

ValuePtr WarningList::read(std::istream& in) {
  auto list = std::make_shared<WarningList>();
  const uint64_t n = io::read_u64(in);
  if (n > (uint64_t(1) << 20)) throw std::runtime_error("implausible warning count in value data");
  list->warnings.resize(size_t(n));
  for (auto& w : list->warnings) {
    w.node = io::read_string(in, 1 << 16);
    w.type = io::read_string(in, 1 << 16);
    w.message = io::read_string(in, 1 << 20);
  }
  return list;
}

Hash128 warnings_key(const Hash128& node_key) { return Hasher().hash(node_key).str("\x01warnings").finish(); }

void append_new(std::vector<Warning>& into, const std::vector<Warning>& from) {
  for (auto& w : from)
    if (std::none_of(into.begin(), into.end(),
                     [&](const Warning& o) { return o.node == w.node && o.message == w.message; }))
      into.push_back(w);
}

TEXGRAPH_REGISTER_VALUE("warnings", &WarningList::read);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
