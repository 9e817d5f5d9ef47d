#include "proximity/contact_warnings.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "proximity/scratchee_model.h"
#include "texgraph/domain/length_units.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

double diagonal(const std::vector<glm::vec3>& pts) {
  if (pts.empty()) return 0;
  glm::vec3 lo = pts[0], hi = pts[0];
  for (const auto& p : pts) lo = glm::min(lo, p), hi = glm::max(hi, p);
  return double(glm::length(hi - lo));
}

}  // namespace

double threshold_in_scene_units(const ParamValue& value, const Samples& samples) {
  const Length length = parse_length(value, "threshold");
  return to_scene_units(length, samples.metres_per_unit(), "threshold");
}

float effective_min_speed(double min_speed, double threshold) {
  return float(min_speed < 0 ? 0.01 * threshold : min_speed);
}

ClosestApproach closest_approach(const Samples& samples, size_t max_times, size_t max_points) {
  ClosestApproach best;
  const size_t n_times = samples.times().size();
  if (n_times == 0) return best;
  const size_t t_step = std::max<size_t>(1, (n_times + max_times - 1) / max_times);
  std::vector<glm::vec3> pos, vel;
  for (size_t p = 0; p < samples.pair_count(); ++p) {
    const ScratcheeModel model(samples, p);
    ScratcheeCursor cursor(model, false);
    for (size_t t = 0; t < n_times; t += t_step) {
      cursor.seek(t);
      samples.scratcher_points(p, t, pos, vel);
      const size_t p_step = std::max<size_t>(1, (pos.size() + max_points - 1) / max_points);
      for (size_t i = 0; i < pos.size(); i += p_step) {
        SurfaceHit hit;
        if (!cursor.closest(pos[i], 1e18f, hit)) continue;
        if (!best.found || double(hit.distance) < best.distance)
          best = {true, double(hit.distance), samples.frames()[t], p};
      }
    }
  }
  return best;
}

std::vector<std::string> setup_warnings(const Samples& samples, double threshold, bool point_samples) {
  std::vector<std::string> out;
  if (samples.pair_count() == 0 || samples.times().empty()) return out;
  const double unit = samples.metres_per_unit();
  const auto pair = samples.pair(0);
  std::vector<glm::vec3> world;
  samples.scratchee_world_positions(0, 0, world);
  const double size = diagonal(world);
  if (size > 0 && threshold > 0.1 * size)
    out.push_back("threshold " + describe_length(threshold, unit) + " is more than 10% of scratchee '" +
                  pair.scratchee + "' (" + describe_length(size, unit) +
                  " across): contacts cover much of it; is the threshold in the scene's units?");
  if (size > 0 && threshold > 0 && threshold < 1e-5 * size)
    out.push_back("threshold " + describe_length(threshold, unit) +
                  " is below what float positions resolve on scratchee '" + pair.scratchee + "' (" +
                  describe_length(size, unit) + " across)");
  if (point_samples && samples.has_scratcher_surface()) {
    samples.scratcher_surface_positions(0, 0, world);
    double area = 0;
    for (const auto& t : samples.scratcher_triangles(0))
      if (t.x < world.size() && t.y < world.size() && t.z < world.size())
        area += 0.5 * double(glm::length(glm::cross(world[t.y] - world[t.x], world[t.z] - world[t.x])));
    const size_t n = samples.point_count(0);
    const double spacing = n ? std::sqrt(area / double(n)) : 0;
    if (threshold > 0 && spacing > 2 * threshold)
      out.push_back("scratcher '" + pair.scratcher + "' is sampled at " + std::to_string(n) +
                    " points about " + describe_length(spacing, unit) +
                    " apart, more than twice the threshold " + describe_length(threshold, unit) +
                    ": contacts will be sparse dots, not the swept footprint (use sampling 'surface' with a "
                    "threshold-based spacing, or a higher density)");
  }
  return out;
}

std::vector<std::string> no_contacts_warning(const Samples& samples, double threshold, float min_speed) {
  std::vector<std::string> out;
  if (samples.pair_count() == 0 || samples.times().empty()) return out;
  const double unit = samples.metres_per_unit();
  const ClosestApproach c = closest_approach(samples);
  std::string w;
  if (c.found && c.distance <= threshold && min_speed > 0)
    w = "no contacts: the parts came within the threshold " + describe_length(threshold, unit) +
        " but never slid past each other faster than min_speed " + num(min_speed) +
        " units/s (they move rigidly together?); min_speed 0 keeps every contact";
  else
    w = "no contacts: nothing came within the threshold " + describe_length(threshold, unit);
  if (c.found)
    w += "; the closest approach seen was " + describe_length(c.distance, unit) + " at frame " +
         num(c.frame) + " ('" + samples.pair(c.pair).scratcher + "' to '" + samples.pair(c.pair).scratchee +
         "')";
  out.push_back(w + "; the maps are blank");
  return out;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
