#pragma once
// Node types defined by the "host application" (these tests), registered at run time through the
// public API exactly as an embedding app would.
#include <atomic>

namespace api_test {

// Registers apitest.scale, apitest.write_text and apitest.spin (once).
void register_host_nodes();

// How many times apitest.scale's compute ran, for checking EvalResult's counts independently.
std::atomic<int>& scale_compute_calls();

}  // namespace api_test
