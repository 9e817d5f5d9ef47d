#pragma once
// animation.sample's value: a lazy Samples (nodes/scene/samples.h). It holds the scene and the
// settings plus small per-object tables (which vertices or surface points to sample, the
// scratchee's mesh), and computes each time's points on demand: 100k points x 10k frames never
// exist at once, and the proximity stage can stream time chunks from many threads (every const
// method is thread-safe: no caches, no mutable state).
//
// Caching: the value serializes as its settings plus the scene, and the reader rebuilds the tables,
// so it can live in any cache. animation.sample is nevertheless declared CachePolicy::Memory: the
// tables take milliseconds to rebuild from scene.load's (disk-cached) scene, cheaper than reading
// a second copy of the scene back from disk.
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_model.h"
#include "scene/skinning.h"
#include "scene/surface_sampling.h"
#include "texgraph/choice.h"
#include "texgraph/domain/length_units.h"
#include "texgraph/domain/samples.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

enum class SamplingMode { Vertices, Surface };
inline constexpr Choice<SamplingMode> kSamplingModes[] = {{"vertices", SamplingMode::Vertices},
                                                          {"surface", SamplingMode::Surface}};

struct SampleSettings {
  std::vector<std::string> scratcher{"arm"};
  std::vector<std::string> scratchee{"plate"};
  // Explicit pairs "SCRATCHER>SCRATCHEE" (each side a name or glob); when non-empty they replace
  // the scratcher x scratchee product.
  std::vector<std::string> pairs;
  bool frames_auto = false;                   // the animation's own range (Scene::frame_range)
  int64_t first_frame = 1, last_frame = 256;  // inclusive, the scene's frame numbers (when not auto)
  int64_t substeps = 1;                       // samples per frame: frame + k / substeps, k < substeps
  double fps = 0;                             // 0: the scene's
  SamplingMode sampling = SamplingMode::Vertices;
  double density = 16.0;  // surface points per square scene unit (world area at the first sample)
  // When set (not negative), surface points are spread for this proximity threshold instead: about
  // one point per (spacing x threshold)^2 of area.
  Length threshold{-1, 0, ""};
  double spacing = 0.0625;
  uint64_t seed = 0;
  // "auto" (the set the base colour texture uses; a generated layout when there is none), "generate",
  // an index or a name
  std::string uv_set = "auto";
};

// Caps that keep a typo from exhausting memory.
constexpr int64_t kMaxSampleTimes = 100'000'000;
constexpr size_t kMaxSurfacePoints = 50'000'000;

// The checks on settings that need no scene (frame range, substeps, fps, density); throws SceneError
// naming the setting. create() runs them too.
void check_settings(const SampleSettings& settings);
// check_settings, then the selectors against the scene (what --dry-run checks): SceneError naming the
// setting when one picks nothing or no pair remains.
void check_selectors(const Scene& scene, const SampleSettings& settings);

class LazySamples final : public Samples {
 public:
  // Resolves names, validates everything, builds the tables. Throws SceneError naming the setting.
  static std::shared_ptr<const LazySamples> create(ScenePtr scene, const SampleSettings& settings);

  size_t pair_count() const override { return pairs_.size(); }
  Pair pair(size_t p) const override;
  const std::vector<double>& times() const override { return times_; }
  const std::vector<double>& frames() const override { return frames_; }
  size_t point_count(size_t p) const override;
  void scratcher_points(size_t p, size_t t, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>& velocities) const override;
  const TriMesh& scratchee_mesh(size_t p) const override;
  int scratchee_uv_set(size_t p) const override;
  bool scratchee_rigid(size_t p) const override;
  glm::dmat4 scratchee_transform(size_t p, size_t t) const override;
  void scratchee_world_positions(size_t p, size_t t, std::vector<glm::vec3>& positions) const override;

  // The scratcher's surface: every mesh of the scratcher node, concatenated.
  bool has_scratcher_surface() const override { return true; }
  const std::vector<glm::uvec3>& scratcher_triangles(size_t p) const override;
  void scratcher_surface_positions(size_t p, size_t t, std::vector<glm::vec3>& positions) const override;

  size_t byte_size() const override;
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);

  const Scene& scene() const { return *scene_; }
  const SampleSettings& settings() const { return settings_; }
  double fps() const { return fps_; }
  // The frame range sampled (settings' or the animation's own).
  std::pair<int64_t, int64_t> frame_range() const { return {first_, last_}; }
  // Results that are probably not what was meant but could be worked around (frames outside the
  // animation, a scratchee without UVs under "auto", ...), for the node to report as warnings.
  const std::vector<std::string>& warnings() const { return warnings_; }
  double metres_per_unit() const override { return scene_->metres_per_unit; }
  // One Samples per scratchee, in the order the pairs first name them, each holding that scratchee's
  // pairs in their order: what a run naming only that scratchee samples. Each shares the scene and
  // tables of `all`. With one scratchee, `all` alone.
  static std::vector<std::shared_ptr<const LazySamples>> by_scratchee(
      const std::shared_ptr<const LazySamples>& all);

  struct Object;  // one scene node's geometry (defined in lazy_samples.cpp)

 private:
  LazySamples() = default;
  ScenePtr scene_;
  SampleSettings settings_;
  double fps_ = kDefaultFps;
  int64_t first_ = 0, last_ = 0;
  std::vector<std::string> warnings_;
  std::vector<double> times_, frames_;
  std::vector<std::shared_ptr<Object>> objects_;
  struct PairRef {
    size_t scratcher, scratchee;
  };
  std::vector<PairRef> pairs_;
  bool layout_generated_ = false, layout_reused_ = false;  // the scratchee's UV layout (summary only)
  // by_scratchee(): the indices of this value's pairs among those the settings make (empty: all).
  std::vector<uint64_t> subset_;
};

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
