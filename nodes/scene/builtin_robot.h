#pragma once
// builtin:robot, closer to the thesis' production test (section 4.2): a robot arm brushing its tool
// end against a curved "body", both UV-mapped.
//
// Y is up. "body" is an open cylinder of radius body_radius around +Y from y = 0 to body_height,
// UV u = angle / 2 pi (angle from +X toward -Z), v = y / body_height. The robot stands on the body's
// axis: node "turret" at height turret_y turns about +Y (yaw = -sweep * cos(2 pi frame / period),
// so 256 frames sweep once from -sweep to +sweep) and bobs up and down by `bob` (period bob_frames);
// its child "upper_arm" reaches out horizontally along the turret's +X to reach; its child "arm"
// (the forearm, a box of length forearm_length and side forearm_width, UV-mapped per face) hangs
// from the end of the upper arm, tilted inwards by tilt_deg() so that its tip's inner edge sinks
// `penetration` into the body. The noise lift of builtin:pendulum (same parameters and seed) swings
// the forearm outwards, so the scratch band around the body has skips.
#include <memory>

#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct RobotGeometry {
  double body_radius = 3.0, body_height = 8.0;
  int body_around = 64, body_along = 16;
  double turret_y = 9.0;
  double reach = 7.0;  // turret axis to the elbow
  double upper_arm_width = 0.6;
  double forearm_length = 6.0, forearm_width = 0.5;
  double penetration = 0.05;
  double sweep_deg = 100.0, period_frames = 512.0;
  double bob = 0.4, bob_frames = 96.0;
  // Inward tilt of the forearm from vertical that puts its tip's inner edge at body_radius - penetration.
  double tilt_deg() const;
  // Height of that edge (at zero bob), and its UV v on the body.
  double contact_height() const;
};

struct RobotParams {
  int subdivisions = 0;  // forearm segments along its length (0 and 1: one)
  int frame_count = 256;
  double noise_amplitude_deg = 30.0;
  uint64_t seed = 0;
  double fps = kDefaultFps;
};

std::shared_ptr<Scene> make_robot_scene(const RobotParams& params, const RobotGeometry& geometry = {});

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
