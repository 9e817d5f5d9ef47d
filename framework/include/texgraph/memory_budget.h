#pragma once
// A memory refusal's message without the throw, for kernels: they throw their own error type, which
// names their input rather than a param (check_memory_budget in node.h throws the same message as a
// NodeError).
#include <cstdint>
#include <string>

namespace texgraph {

// check_memory_budget's message for a working set of `bytes`, or "" when it fits the budget.
std::string memory_refusal(uint64_t budget, double bytes, const std::string& node_type,
                           const std::string& what, const std::string& lower);

}  // namespace texgraph
