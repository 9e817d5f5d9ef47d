#pragma once
// The proximity nodes' side of the kernels' errors: both nodes name the kernel inputs' params alike.
// Used by the nodes' computes and by the contact streams they output, which run the kernels later,
// when a consumer reads them.
#include <utility>

#include "proximity/proximity_error.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

inline const char* node_param(ProximityInput input) {
  switch (input) {
    case ProximityInput::Samples:
      return "samples";
    case ProximityInput::Threshold:
      return "threshold";
    case ProximityInput::Penetration:
      return "penetration";
    case ProximityInput::Resolution:
      return "resolution";
  }
  return "";
}

// Runs f(), turning a ProximityError into NodeError(its param, message).
template <class F>
auto map_proximity_errors(F&& f) -> decltype(f()) {
  return map_kernel_errors<ProximityInput>(node_param, std::forward<F>(f));
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
