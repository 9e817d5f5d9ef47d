#include "scene/builtin_robot.h"

#include <cmath>
#include <numbers>

#include "scene/animation_eval.h"
#include "scene/builtin_pendulum.h"
#include "scene/primitives.h"
#include "texgraph/builtin_source.h"
#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {
constexpr double kPi = std::numbers::pi;
double rad(double d) { return d * kPi / 180; }
}  // namespace

double RobotGeometry::tilt_deg() const {
  // Inner tip edge at radius reach - h cos(b) - L sin(b) = body_radius - penetration; fixed point in b.
  const double h = forearm_width / 2, L = forearm_length, target = reach - (body_radius - penetration);
  double b = std::asin(std::clamp(target / L, -1.0, 1.0));
  for (int i = 0; i < 50; ++i) b = std::asin(std::clamp((target - h * std::cos(b)) / L, -1.0, 1.0));
  return b * 180 / kPi;
}

double RobotGeometry::contact_height() const {
  const double b = rad(tilt_deg()), h = forearm_width / 2;
  return turret_y + h * std::sin(b) - forearm_length * std::cos(b);
}

std::shared_ptr<Scene> make_robot_scene(const RobotParams& p, const RobotGeometry& g) {
  if (p.subdivisions < 0) throw SceneError(SceneInput::Subdivisions, "must be >= 0");
  if (p.subdivisions > 1'000'000) throw SceneError(SceneInput::Subdivisions, "too many forearm segments");
  if (p.frame_count < 1) throw SceneError(SceneInput::FrameCount, "must be >= 1");
  if (!(p.fps > 0) || !std::isfinite(p.fps)) throw SceneError(SceneInput::Fps, "must be positive");
  if (!std::isfinite(p.noise_amplitude_deg) || p.noise_amplitude_deg < 0)
    throw SceneError(SceneInput::NoiseAmplitude, "must be a finite angle >= 0 (degrees)");
  auto scene = std::make_shared<Scene>();
  scene->source = builtin_source("robot");
  scene->fps = p.fps;
  scene->fps_from_file = true;
  scene->meshes.push_back(
      make_cylinder("body", g.body_radius, 0.0, g.body_height, g.body_around, g.body_along));
  const double uw = g.upper_arm_width / 2, fh = g.forearm_width / 2;
  scene->meshes.push_back(make_uv_box("upper_arm", {0, -uw, -uw}, {g.reach, uw, uw}, 1));
  scene->meshes.push_back(
      make_uv_box("arm", {-fh, -g.forearm_length, -fh}, {fh, 0, fh}, std::max(1, p.subdivisions)));

  SceneNode body, turret, upper, arm;
  body.name = "body";
  body.meshes = {0};
  turret.name = "turret";
  turret.rest_translation = {0, g.turret_y, 0};
  turret.rest = compose_trs(turret.rest_translation, turret.rest_rotation, turret.rest_scale);
  upper.name = "upper_arm";
  upper.parent = 1;
  upper.meshes = {1};
  arm.name = "arm";
  arm.parent = 2;
  arm.meshes = {2};
  arm.rest_translation = {g.reach, 0, 0};
  const double tilt = rad(g.tilt_deg());
  arm.rest_rotation = glm::angleAxis(-tilt, glm::dvec3(0, 0, 1));
  arm.rest = compose_trs(arm.rest_translation, arm.rest_rotation, arm.rest_scale);

  // CUBICSPLINE keys per frame with analytic tangents, as for the pendulum.
  for (Track* t : {&turret.rotation, &arm.rotation})
    t->interpolation = Interpolation::CubicSpline, t->width = 4;
  turret.translation.interpolation = Interpolation::CubicSpline;
  turret.translation.width = 3;
  PendulumParams noise;
  noise.noise_amplitude_deg = p.noise_amplitude_deg;
  noise.seed = p.seed;
  const double ws = 2 * kPi / g.period_frames, wb = 2 * kPi / g.bob_frames, sweep = rad(g.sweep_deg);
  for (int f = 0; f <= p.frame_count + 1; ++f) {
    const double t = f / p.fps;
    const double yaw = -sweep * std::cos(ws * f), yaw_rate = sweep * ws * std::sin(ws * f) * p.fps;
    const double sy = std::sin(yaw / 2), cy = std::cos(yaw / 2);
    const double dsy = 0.5 * yaw_rate * cy, dcy = -0.5 * yaw_rate * sy;
    turret.rotation.times.push_back(t);
    for (double v : {0.0, dsy, 0.0, dcy, 0.0, sy, 0.0, cy, 0.0, dsy, 0.0, dcy})
      turret.rotation.values.push_back(v);
    const double y = g.turret_y + g.bob * std::sin(wb * f), y_rate = g.bob * wb * std::cos(wb * f) * p.fps;
    turret.translation.times.push_back(t);
    for (double v : {0.0, y_rate, 0.0, 0.0, y, 0.0, 0.0, y_rate, 0.0}) turret.translation.values.push_back(v);
    // The forearm's angle about +Z: -(tilt - lift); lifting swings the tip outwards.
    double lift, lift_rate;
    pendulum_lift(noise, t, lift, lift_rate);
    const double a = -(tilt - lift), a_rate = lift_rate;
    const double sz = std::sin(a / 2), cz = std::cos(a / 2);
    const double dsz = 0.5 * a_rate * cz, dcz = -0.5 * a_rate * sz;
    arm.rotation.times.push_back(t);
    for (double v : {0.0, 0.0, dsz, dcz, 0.0, 0.0, sz, cz, 0.0, 0.0, dsz, dcz})
      arm.rotation.values.push_back(v);
  }
  scene->nodes = {body, turret, upper, arm};
  scene->time_end = (p.frame_count + 1) / p.fps;
  scene->range_first = 1;
  scene->range_last = p.frame_count;
  return scene;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
