#pragma once
// Synthetic inputs for the image benchmarks: contacts shaped like the thesis' pendulum (arcs of strokes
// with skips), a UV layout of islands, and the base texture.
#include <cstddef>
#include <string>

#include "texgraph/domain/contacts.h"
#include "texgraph/domain/uv_layout.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace bench {

// n contacts in strokes of 2000 samples along noisy arcs; uv, direction and previous filled (the other
// arrays are left empty to keep 10M contacts at 200 MB).
Contacts pendulum_contacts(size_t n, uint64_t seed = 1);

// A 6 x 6 grid of rectangular islands with gaps between them (about 70% of the tile covered).
UvLayout grid_layout();

// User + system CPU seconds of this process so far (all threads).
double cpu_seconds();
double sys_seconds();  // the system (kernel) part: page faults, file I/O

// Current resident set size, in MiB.
double rss_mib();

// Peak resident set size of this process so far, in MiB.
double peak_rss_mib();

}  // namespace bench
TEXGRAPH_END_NAMESPACE  // namespace texgraph
