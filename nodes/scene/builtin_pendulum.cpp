#include "scene/builtin_pendulum.h"

#include <cmath>
#include <numbers>

#include "scene/animation_eval.h"
#include "scene/noise.h"
#include "scene/primitives.h"
#include "texgraph/builtin_source.h"
#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {
constexpr double kPi = std::numbers::pi;
double rad(double deg) { return deg * kPi / 180.0; }

// Noise timing: base frequency in noise-lattice cells per second, and the slow modulations of the
// frequency and of the amplitude (the thesis animated the noise node's frequency and implode).
constexpr double kNoiseFrequency = 0.5;          // cells per second
constexpr double kFrequencyPeriod = 256 / 24.0;  // seconds
constexpr double kFrequencyDepth = 0.5;          // frequency varies by +-50 %
constexpr double kAmplitudePeriod = 192 / 24.0;
constexpr double kAmplitudeDepth = 0.25;
constexpr double kNoiseGain = 2.5;
}  // namespace

double PendulumGeometry::pivot_y() const {
  const double a = rad(tilt_deg);
  return arm_length * std::cos(a) + 0.5 * arm_width * std::sin(a) - penetration;
}

double PendulumGeometry::end_radius() const { return arm_length * std::sin(rad(tilt_deg)); }

double PendulumGeometry::contact_radius() const {
  return end_radius() - 0.5 * arm_width * std::cos(rad(tilt_deg));
}

int64_t pendulum_arm_vertices(int s) { return s <= 0 ? 8 : 8 * int64_t(s) + 10; }

void pendulum_lift(const PendulumParams& p, double t, double& lift, double& rate) {
  lift = rate = 0;
  if (!(p.noise_amplitude_deg > 0)) return;
  const double wf = 2 * kPi / kFrequencyPeriod, wa = 2 * kPi / kAmplitudePeriod;
  // phase' = f0 (1 + depth sin(wf t)), integrated in closed form.
  const double phase = kNoiseFrequency * (t + kFrequencyDepth * (1 - std::cos(wf * t)) / wf);
  const double phase_rate = kNoiseFrequency * (1 + kFrequencyDepth * std::sin(wf * t));
  const double amp = rad(p.noise_amplitude_deg);
  const double a = amp * (1 - kAmplitudeDepth + kAmplitudeDepth * std::sin(wa * t + 1.3));
  const double a_rate = amp * kAmplitudeDepth * wa * std::cos(wa * t + 1.3);
  // Gradient noise peaks well below its bound; scaled so typical lobes reach 0.5..1, clamped to 1.
  const NoiseSample raw = gradient_noise_1d(phase + 0.37, p.seed);
  const double v = kNoiseGain * raw.value, dv = kNoiseGain * raw.slope;
  // Lift only (the end never digs in deeper than the graze): the positive lobes of the noise.
  const double m = v <= 0 ? 0.0 : std::min(v, 1.0);
  const double dm = (v > 0 && v < 1) ? dv : 0.0;
  lift = a * m;
  rate = a_rate * m + a * dm * phase_rate;
}

std::shared_ptr<Scene> make_pendulum_scene(const PendulumParams& p, const PendulumGeometry& g) {
  if (p.subdivisions < 0) throw SceneError(SceneInput::Subdivisions, "must be >= 0");
  if (p.frame_count < 1) throw SceneError(SceneInput::FrameCount, "must be >= 1");
  if (!(p.fps > 0) || !std::isfinite(p.fps)) throw SceneError(SceneInput::Fps, "must be positive");
  if (!std::isfinite(p.noise_amplitude_deg) || p.noise_amplitude_deg < 0)
    throw SceneError(SceneInput::NoiseAmplitude, "must be a finite angle >= 0 (degrees)");
  if (pendulum_arm_vertices(p.subdivisions) > 50'000'000)
    throw SceneError(SceneInput::Subdivisions,
                     "too many arm vertices (" + std::to_string(pendulum_arm_vertices(p.subdivisions)) + ")");

  auto scene = std::make_shared<Scene>();
  scene->source = builtin_source("pendulum");
  scene->fps = p.fps;
  scene->fps_from_file = true;

  SceneNode plate;
  plate.name = "plate";
  plate.meshes = {0};
  scene->meshes.push_back(make_plate("plate", g.plate_size, g.plate_segments));

  const int cross = p.subdivisions == 0 ? 1 : 2, along = std::max(1, p.subdivisions);
  const double hw = 0.5 * g.arm_width;
  scene->meshes.push_back(
      make_box_grid("arm", {-hw, -g.arm_length, -hw}, {hw, 0.0, hw}, cross, along, cross));

  SceneNode pivot;
  pivot.name = "pivot";
  pivot.rest_translation = g.pivot();
  pivot.rest = compose_trs(pivot.rest_translation, pivot.rest_rotation, pivot.rest_scale);
  SceneNode arm;
  arm.name = "arm";
  arm.parent = 1;
  arm.meshes = {1};

  // One CUBICSPLINE key per frame with analytic tangents (units per second).
  const int last = p.frame_count + 1;
  Track& swing = pivot.rotation;
  Track& tilt = arm.rotation;
  for (Track* t : {&swing, &tilt}) {
    t->interpolation = Interpolation::CubicSpline;
    t->width = 4;
  }
  const double alpha = rad(g.tilt_deg);
  const double swing_amp = rad(g.swing_amplitude_deg), w_swing = 2 * kPi / g.swing_period_frames;
  for (int f = 0; f <= last; ++f) {
    const double t = f / p.fps;
    const double theta = -swing_amp * std::cos(w_swing * f);
    const double theta_rate = swing_amp * w_swing * std::sin(w_swing * f) * p.fps;
    // q = (0, sin(theta/2), 0, cos(theta/2)); dq/dt = theta'/2 (0, cos, 0, -sin). In, value, out.
    const double sy = std::sin(theta / 2), cy = std::cos(theta / 2);
    const double dsy = 0.5 * theta_rate * cy, dcy = -0.5 * theta_rate * sy;
    swing.times.push_back(t);
    for (double v : {0.0, dsy, 0.0, dcy, 0.0, sy, 0.0, cy, 0.0, dsy, 0.0, dcy}) swing.values.push_back(v);

    double lift, lift_rate;
    pendulum_lift(p, t, lift, lift_rate);
    const double beta = alpha + lift;
    const double sx = std::sin(beta / 2), cx = std::cos(beta / 2);
    const double dsx = 0.5 * lift_rate * cx, dcx = -0.5 * lift_rate * sx;
    tilt.times.push_back(t);
    for (double v : {dsx, 0.0, 0.0, dcx, sx, 0.0, 0.0, cx, dsx, 0.0, 0.0, dcx}) tilt.values.push_back(v);
  }
  arm.rest_rotation = glm::angleAxis(alpha, glm::dvec3(1, 0, 0));
  arm.rest = glm::mat4_cast(arm.rest_rotation);

  scene->nodes = {plate, pivot, arm};
  // Plate first as node 0, pivot 1, arm 2 (child of pivot).
  scene->nodes[2].parent = 1;
  scene->time_begin = 0;
  scene->time_end = last / p.fps;
  scene->range_first = 1;
  scene->range_last = p.frame_count;
  return scene;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
