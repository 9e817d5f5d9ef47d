#pragma once
// The warnings a cached result carries: those of the node that made it and of everything upstream of it,
// so that serving the result from the cache (in memory or on disk) replays them as a fresh run would.
#include <memory>
#include <string>
#include <vector>

#include "texgraph/evaluate.h"
#include "texgraph/hash.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_NAMESPACE

class WarningList final : public Value {
 public:
  std::vector<Warning> warnings;
  std::string type_name() const override { return "warnings"; }
  size_t byte_size() const override;
  bool serialize(std::ostream& out) const override;
  static ValuePtr read(std::istream& in);
};

// Where a node's warnings are cached: beside its output ports, under a key derived from the node's key.
Hash128 warnings_key(const Hash128& node_key);

// Appends the warnings of `from` that `into` does not hold yet (same node and message), in order.
void append_new(std::vector<Warning>& into, const std::vector<Warning>& from);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
