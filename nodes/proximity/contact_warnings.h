#pragma once
// What proximity.filter and proximity.texels say when a result is probably not what was meant: no
// contacts at all (with the closest approach seen, so the user knows how far off the threshold is),
// a threshold out of proportion to the scratchee, scratcher points spaced wider than the threshold.
// Also the two params both nodes read the same way: threshold (a length) and min_speed.
#include <string>
#include <vector>

#include "texgraph/domain/samples.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

// The threshold param (a number in scene units or a length such as "2mm") in scene units, converted
// with the scene's declared unit. Throws NodeError("threshold", ...).
double threshold_in_scene_units(const ParamValue& value, const Samples& samples);
// min_speed < 0 means automatic: 1% of the threshold per second, which drops parts moving rigidly
// together (their relative speed is float noise) and keeps anything that really slides.
float effective_min_speed(double min_speed, double threshold);

struct ClosestApproach {
  bool found = false;
  double distance = 0, frame = 0;
  size_t pair = 0;
};
// The smallest scratcher-to-scratchee distance over (a bounded subset of) the sampled times and
// points: every time when there are at most `max_times`, else evenly spread ones; likewise points.
ClosestApproach closest_approach(const Samples& samples, size_t max_times = 400, size_t max_points = 2000);

// The warnings known before any contact is computed. `point_samples`: the scratcher is sampled at points
// (proximity.filter), so their spacing is compared with the threshold.
std::vector<std::string> setup_warnings(const Samples& samples, double threshold, bool point_samples);
// The warning for a run that kept no contacts: why (nothing within the threshold, or nothing sliding
// faster than min_speed) and the closest approach seen. Empty when there are no pairs or times.
std::vector<std::string> no_contacts_warning(const Samples& samples, double threshold, float min_speed);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
