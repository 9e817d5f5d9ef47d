#pragma once
// Procedural scratch imagery: seeded thin strokes of bare metal, as the colour image the thesis blends
// over the base texture (RGBA, alpha = stroke coverage, so the base shows between strokes) and a height
// image for the bump (1 = intact surface, grooves lower).
//
// Sizes are in UV units, so the look does not change with the resolution; with a world-per-UV map
// (texel_density.h) length, width and density are in scene units instead, so strokes keep their world
// size on islands packed at any texel density. With the scratchee's surface (scratch_surface.h) strokes
// are laid out on it instead: they walk world lengths across its triangles and go on across UV seams
// into the neighbouring island. Strokes wrap around the tile edges (the images tile). Coverage and
// groove are averaged over each texel's width, so a finer map averaged down gives the coarser one. With a
// direction map (the histogram's "direction" output: channels (sum w cos 2t, sum w sin 2t) in UV space),
// strokes turn to follow the local sliding direction. Each texel keeps the stroke that covers it most (ties:
// the lower stroke id), so the result does not depend on drawing order or thread count.
//
// With a wear mask (the heat map, or a 1-channel wear value in [0, 1]) the strokes follow the contacts: a
// stroke starts at a random point with probability equal to the wear there, is deeper and wider where the
// wear is higher, and ends where the wear drops to 0 (the end of the contact track; the wear is read
// with holes narrower than 0.002 UV closed, the gaps between sampled contacts at a fine resolution).
// Following a direction map (follow = 1), a stroke also ends where the sliding direction has turned more than
// `max_turn` from its start (the motion reversing or turning a corner, the end of a drawer's travel): it
// ends, it does not hook.
#include <array>
#include <cstdint>
#include <vector>

#include "texgraph/choice.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

struct ScratchSurface;

enum class ScratchProfile { V, U, Flat };
inline constexpr Choice<ScratchProfile> kScratchProfiles[] = {
    {"v", ScratchProfile::V}, {"u", ScratchProfile::U}, {"flat", ScratchProfile::Flat}};

struct ScratchParams {
  int width = 1024, height = 1024;
  uint64_t seed = 1;
  double density = 5000;     // strokes per unit UV area
  double length = 0.05;      // mean stroke length (UV); individual strokes 0.4x .. 1.6x
  double width_uv = 0.0015;  // mean stroke width (UV); individual strokes 0.5x .. 1.5x
  double depth = 0.6;        // groove depth (height units); individual strokes 0.4x .. 1x
  ScratchProfile profile = ScratchProfile::V;
  double curvature = 0.5;                // largest turn over a stroke, radians
  double angle = 0.0;                    // mean stroke direction, radians from +U towards +V
  double spread = 3.14159265358979;      // directions are angle +- spread/2 (pi: any direction)
  double follow = 1.0;                   // 0..1: how strongly strokes turn towards the direction map
  double max_turn = 0.7853981633974483;  // radians: the map turning more from the start ends the stroke
  std::array<float, 3> metal = {0.80f, 0.80f, 0.82f};  // display colour of fresh bare metal
  double severity =
      1.0;  // how readily the surface scratches: scales the start probability (up to 1) and depth
  // Optional maps, not owned, any size (looked up at the nearest texel):
  // world length per UV length (world_per_uv_map): then length and width are in scene units, density is
  // strokes per square scene unit, and a stroke ends where it leaves the charts (a scale of 0);
  const ImageBuffer* world_per_uv = nullptr;
  // contact depth in [0, 1] (1 channel): groove depth and width follow it rather than the wear, so a
  // light brush gives fine shallow scratches and a deep penetration deep grooves.
  const ImageBuffer* contact_depth = nullptr;
  // The scratchee's surface (scratch_surface.h): then strokes are laid out on it in world units and cross
  // UV seams into the neighbouring island (world_per_uv is not needed), ending at the surface's borders.
  const ScratchSurface* surface = nullptr;
};

// The largest world-per-UV scale a layout may have relative to the pattern before it would need more
// than this many candidate strokes (scratch_pattern throws std::invalid_argument naming density).
constexpr double kMaxCandidateStrokes = 8e6;

struct ScratchImages {
  ImageBuffer color;   // RGBA, linear light, straight alpha
  ImageBuffer height;  // 1 channel in [0, 1]
};

// The wear mask: an RGBA heat map (mask_is_color: its red is read as a display value, as the thesis' blend
// reads it) or a 1-2 channel wear value; any size (looked up at the nearest texel).
struct WearMask {
  const ImageBuffer* image = nullptr;
  bool is_color = true;
};

// One stroke's centre line, pixel space (x right, y down, not wrapped), and its start's wear.
struct StrokePath {
  std::vector<std::array<float, 2>> points;
  std::vector<size_t> gaps;  // k where points k-1 and k are in different UV islands (a seam): no line
  float wear = 1.f;
};

// The strokes scratch_pattern draws (those it drops, with fewer than 2 points, are left out).
std::vector<StrokePath> scratch_stroke_paths(const ScratchParams& params,
                                             const ImageBuffer* direction = nullptr, WearMask mask = {},
                                             int threads = 0);

// Throws std::invalid_argument for non-positive sizes or a direction map with < 2 channels.
ScratchImages scratch_pattern(const ScratchParams& params, const ImageBuffer* direction = nullptr,
                              int threads = 0, WearMask mask = {});

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
