#pragma once
// builtin:pendulum, the thesis' test set-up (section 4.1, figures 4.1-4.4), with no files needed.
//
// Y is up. The scratchee "plate" is a flat square in the XZ plane at y = 0 with a clean 0..1 UV
// layout (u = 0.5 + x / size, v = 0.5 - z / size). The scratcher "arm" is a rectangular prism
// hung from a pivot above the plate: node "pivot" (fixed position, animated rotation about +Y) has
// the child "arm" (animated rotation about its local +X). The arm hangs tilted `tilt_deg` from
// vertical, so its lower end is `end_radius()` from the pivot's vertical axis, and it swings about
// that axis like a pendulum, angle(frame) = -swing_amplitude * cos(2 pi frame / swing_period_frames):
// the lower end sweeps a circular arc over the plate, centred on pivot_uv() with radius
// end_radius_uv() in UV. The default 256 frames are half a period, one sweep from -60 to +60
// degrees, so each part of the arc is passed once (a gap left by a skip is not painted over). The lowest
// vertices sink `penetration` into the plate (a graze) all along the arc, so with noise 0 there is no gap.
//
// Noise (the thesis' Maya noise node on a joint axis, with animated frequency and implode) adds a
// lift angle >= 0 to the tilt: lift(t) = a(t) * max(0, n(phase(t))), n = seeded gradient noise,
// a(t) and the frequency (d phase / dt) both vary slowly over time. Lifting swings the end up and
// outwards, off the plate: the contact arc gets gaps where the end skips.
//
// Channels are stored as glTF CUBICSPLINE keys, one per frame from frame 0 to frame_count + 1, with
// the analytic derivatives as tangents: the evaluator treats the built-in like any keyframed file.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>

#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Geometry of the set-up, in scene units (read by tests that check maps against it).
struct PendulumGeometry {
  double plate_size = 20.0;             // square side; the plate spans [-10, 10] in x and z
  int plate_segments = 8;               // quads per side
  double arm_length = 12.0;             // pivot to the lower end, along the arm
  double arm_width = 1.0;               // square cross-section side
  double tilt_deg = 30.0;               // arm axis from vertical (toward -Z at swing angle 0)
  double pivot_x = 0.0, pivot_z = 4.0;  // above the plate point (0, 4): UV (0.5, 0.3)
  double penetration = 0.1;             // depth of the lowest vertices below the plate (noise 0)
  double swing_amplitude_deg = 60.0;
  double swing_period_frames = 512.0;
  double fps = kDefaultFps;  // default frame rate

  // Pivot height: the lowest vertices (inner lower edge) end `penetration` below y = 0.
  double pivot_y() const;
  glm::dvec3 pivot() const { return {pivot_x, pivot_y(), pivot_z}; }
  // Horizontal distance from the pivot's vertical axis to the centre of the arm's lower end.
  double end_radius() const;
  // Radius of the lowest (inner lower) edge, the vertices that touch first.
  double contact_radius() const;
  glm::dvec2 uv_of(double x, double z) const { return {0.5 + x / plate_size, 0.5 - z / plate_size}; }
  glm::dvec2 pivot_uv() const { return uv_of(pivot_x, pivot_z); }
  double end_radius_uv() const { return end_radius() / plate_size; }
};

struct PendulumParams {
  // 0: the thesis' 8-vertex prism. s >= 1: a 2 x 2 grid over the cross-section and s segments along
  // the length, 8 s + 10 vertices (s = 27: the thesis' 226 vertices, figure 4.3b).
  int subdivisions = 0;
  int frame_count = 256;
  double noise_amplitude_deg = 30.0;  // peak of the lift envelope, degrees
  uint64_t seed = 0;
  double fps = kDefaultFps;
};

// Vertex count of the arm for a subdivision level.
int64_t pendulum_arm_vertices(int subdivisions);

// Lift angle (radians) and its rate (radians per second) at time t.
void pendulum_lift(const PendulumParams& p, double t, double& lift, double& rate);

std::shared_ptr<Scene> make_pendulum_scene(const PendulumParams& params,
                                           const PendulumGeometry& geometry = {});

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
