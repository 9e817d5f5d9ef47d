#pragma once
// proximity.filter's computation (thesis section 3.2, figure 3.1): for every sampled scratcher point
// at every sampled time, the closest point on the scratchee's surface; kept if within the threshold,
// with its UV on the scratchee's chosen UV set.
//
// Side (the thesis' far-side problem, section 4.2):
//   Both  : the thesis. distance = unsigned distance to the closest point; kept iff distance <= threshold.
//   Outer : distance is signed by the normal of the closest triangle at the closest point (geometric
//           by winding, or the interpolated shading normal): negative when the point is behind the
//           surface (penetrating). Kept iff -penetration <= distance <= threshold, both inclusive.
//           A point that has gone more than half-way through a thin part is closer to the far face
//           and, seen from there, is just inside it: without history it counts on the far face when
//           penetration tolerance allows. Points on the near side never reach the far face.
// Bounds are inclusive: a point at exactly the threshold is a contact.
//
// Weights, direction and strokes: see contact_math.h. previous[i] links a contact to the same
// scratcher point's contact at the previous sampled time when that one is on the same UV island
// (same pair), so strokes can be drawn as segments.
//
// Contacts are ordered by time, then pair, then scratcher point id: deterministic for any thread count.
#include <cstddef>
#include <memory>

#include "proximity/contact_math.h"
#include "proximity/time_chunks.h"
#include "texgraph/domain/contacts.h"
#include "texgraph/domain/samples.h"
#include "texgraph/domain/uv_layout.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

struct ProximitySettings {
  float threshold = 1.5f;
  Side side = Side::Outer;
  NormalSource normal = NormalSource::Geometric;
  float penetration = -1.f;     // scene units; < 0 means half the threshold
  float min_speed = 0.f;        // tangential relative speed (units/s) below which nothing is kept
  size_t chunk_times = 0;       // sampled times per parallel task; 0: about 64k queries per task
  size_t chunks_in_flight = 0;  // chunks computed ahead of the in-order merge (memory); 0: 2 x threads + 2
  uint64_t memory_budget = UINT64_MAX;  // a whole contact list projected to need more is refused
};

// The penetration tolerance in use (resolves the "half the threshold" default).
float effective_penetration(const ProximitySettings& s);
// Throws ProximityError (Threshold, Penetration) for a threshold or penetration that is NaN or
// infinite, or a negative threshold.
void validate(const ProximitySettings& s);

struct ProximityResult {
  std::shared_ptr<Contacts> contacts;
  std::shared_ptr<UvLayout> layout;
};

// Every pair must have the same scratchee (ProximityError on Samples otherwise): contacts of several
// scratchers land in one UV layout.
ProximityResult filter_contacts(const Samples& samples, const ProximitySettings& settings,
                                const ProgressFn& progress = {});

// The same contacts as a stream (time_chunks.h): checked and prepared now (scratchee models, layout),
// computed when consumed. Keeps `samples` alive.
struct StreamResult {
  std::shared_ptr<ContactStream> contacts;
  std::shared_ptr<UvLayout> layout;
};
StreamResult filter_contact_stream(std::shared_ptr<const Samples> samples, const ProximitySettings& settings);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
