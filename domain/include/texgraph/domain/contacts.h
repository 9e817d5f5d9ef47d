#pragma once
// Contacts: where the scratcher came within the threshold of the scratchee, in the scratchee's
// UV space. Structure of arrays so histogramming and serialization stream through memory.
#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "texgraph/export.h"
#include "texgraph/huge_page_allocator.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

class Contacts final : public Value {
 public:
  // One entry per kept query, all arrays the same length (huge-page backed: they reach hundreds of MB).
  HugePageVector<glm::vec2> uv;  // on the chosen UV set; U right, V up (glTF-style V is converted at import)
  HugePageVector<glm::vec3> position;   // closest point on the scratchee, world space
  HugePageVector<uint32_t> triangle;    // scratchee triangle index
  HugePageVector<float> distance;       // scratcher point to surface (signed: < 0 means penetrating)
  HugePageVector<float> time;           // seconds
  HugePageVector<uint32_t> point_id;    // scratcher sample point id
  HugePageVector<uint32_t> pair;        // scratcher/scratchee pair index
  HugePageVector<float> depth;          // threshold - distance (>= 0): how far inside the threshold
  HugePageVector<float> wear;           // Archard-style: depth * sliding distance since previous sample
  HugePageVector<glm::vec2> direction;  // unit sliding direction in UV space (axial), (0,0) if unknown
  HugePageVector<int32_t>
      previous;  // index of the same point's contact on the previous sample of the same
                 // stroke (same pair, same UV island), or -1: strokes for segment splatting

  float threshold = 0.f;
  size_t size() const { return uv.size(); }
  void reserve(size_t n);
  void resize(size_t n);
  // Appends every entry of `o` (previous indices are rebased).
  void append(const Contacts& o);

  std::string type_name() const override { return "contacts"; }
  size_t byte_size() const override;
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
};

// Contacts produced on demand, a chunk of sampled times at a time, in the order of the Contacts they
// stand for: a consumer that only sums them (a histogram) holds one chunk, never all of them, and a
// consumer that needs the whole list gets it from materialize() (what ComputeContext::input() hands
// nodes). Not written to the disk cache: what is cached is what consumers make of it.
class ContactStream : public LazyValue {
 public:
  // chunk: the contacts of a run of sampled times, self-contained (Contacts::previous indexes the
  // chunk). Entries [first, size) are the chunk's; entries before `first` are the sampled time just
  // before it, there only so strokes can start there (previous may point at them): consumers skip them.
  using Sink = std::function<void(const Contacts& chunk, size_t first)>;
  using Progress = std::function<void(double)>;  // may throw to cancel

  std::string type_name() const override { return "contacts"; }
  bool serialize(std::ostream&) const override { return false; }
  size_t byte_size() const override;
  std::string summary() const override;
  ValuePtr materialize() const override;
  std::shared_ptr<const Contacts> contacts() const;  // materialize(), typed
  // when_empty()'s warnings when `made` holds no contacts.
  std::vector<std::string> warnings_about(const Value& made) const override;

  // Sampled times the stream covers.
  virtual size_t time_count() const = 0;
  virtual float threshold() const = 0;
  // Calls sink with the contacts of sampled times [t_begin, t_end), in time order, one chunk per call,
  // from this thread. The contacts are those materialize() gives for these times, with the same values.
  virtual void stream(size_t t_begin, size_t t_end, const Sink& sink,
                      const Progress& progress = {}) const = 0;

  // The warnings for a stream that turns out to hold no contacts (why, and how close the parts came):
  // its producer cannot count them up front, so the consumer that does (a histogram summing the
  // stream, or ComputeContext::input() materializing it, through warnings_about) warns with these.
  // Unset: nothing to say.
  std::function<std::vector<std::string>()> when_empty;

 protected:
  // All contacts at once.
  virtual std::shared_ptr<const Contacts> compute_all() const = 0;

 private:
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const Contacts> all_;
};

// UDIM tile of a UV coordinate: 1001 + floor(u) + 10 * floor(v). u in [0,1) is tile column 0.
int udim_of(glm::vec2 uv);

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
