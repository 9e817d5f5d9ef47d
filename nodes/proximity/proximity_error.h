#pragma once
// What the proximity kernels throw for input they cannot work with: a KernelError naming which of
// their inputs is at fault. The nodes map these to their params (node_errors.h).
#include <cstdint>
#include <string>

#include "texgraph/domain/kernel_error.h"
#include "texgraph/export.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

enum class ProximityInput {
  Samples,      // the sampled parts: a malformed scratchee or scratcher, a singular transform
  Threshold,    // ProximitySettings::threshold, and what its size makes (too many contacts to hold)
  Penetration,  // ProximitySettings::penetration
  Resolution,   // TexelSettings::width, height
};
using ProximityError = KernelError<ProximityInput>;

// Refuses a working set larger than the budget before it is allocated, blaming `input` (the message is
// check_memory_budget's: `node_type` would need ... for `what`; lower `lower` ...).
inline void refuse_over_budget(uint64_t budget, double bytes, ProximityInput input,
                               const std::string& node_type, const std::string& what,
                               const std::string& lower) {
  std::string refusal = memory_refusal(budget, bytes, node_type, what, lower);
  if (!refusal.empty()) throw ProximityError(input, refusal);
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
