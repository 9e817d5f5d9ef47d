#pragma once
// A lazy value with something to say about the value it makes that only making it can tell (a
// stream of contacts that turns out to be empty). Whoever materializes it, ComputeContext::input()
// or the evaluation's results, reports these warnings for the node that produced it.
#include <string>
#include <vector>

#include "texgraph/value.h"

namespace texgraph {

class WarnsWhenMade {
 public:
  virtual ~WarnsWhenMade() = default;
  // Warnings about `made`, what materialize() gave.
  virtual std::vector<std::string> warnings_about(const Value& made) const = 0;
};

}  // namespace texgraph
