#include "texgraph/domain/contacts.h"

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <istream>
#include <mutex>
#include <ostream>
#include <stdexcept>

TEXGRAPH_BEGIN_NAMESPACE

int udim_of(glm::vec2 uv) {
  int u = int(std::floor(uv.x)), v = int(std::floor(uv.y));
  return 1001 + u + 10 * v;
}

size_t ContactStream::byte_size() const {
  std::lock_guard lock(mutex_);
  return 256 + (all_ ? all_->byte_size() : 0);
}

std::string ContactStream::summary() const {
  std::lock_guard lock(mutex_);
  if (all_) return all_->summary();
  return fmt::format("contacts streamed over {} sampled times", time_count());
}

std::shared_ptr<const Contacts> ContactStream::contacts() const {
  // Held while computing: a second consumer waits for the first one's list rather than making its own.
  std::lock_guard lock(mutex_);
  // Isolated: while this thread waits inside compute_all's parallel work it must not pick up another
  // task that asks for the same list (it would lock the mutex it holds).
  if (!all_) all_ = tbb::this_task_arena::isolate([&] { return compute_all(); });
  return all_;
}

ValuePtr ContactStream::materialize() const { return contacts(); }

std::vector<std::string> ContactStream::warnings_about(const Value& made) const {
  auto* c = dynamic_cast<const Contacts*>(&made);
  if (!when_empty || !c || c->size() != 0) return {};
  return when_empty();
}

void Contacts::reserve(size_t n) {
  uv.reserve(n), position.reserve(n), triangle.reserve(n), distance.reserve(n), time.reserve(n);
  point_id.reserve(n), pair.reserve(n), depth.reserve(n), wear.reserve(n), direction.reserve(n);
  previous.reserve(n);
}

void Contacts::resize(size_t n) {
  uv.resize(n), position.resize(n), triangle.resize(n), distance.resize(n), time.resize(n);
  point_id.resize(n), pair.resize(n), depth.resize(n), wear.resize(n), direction.resize(n);
  previous.resize(n, -1);
}

void Contacts::append(const Contacts& o) {
  const int32_t base = int32_t(size());
  auto cat = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
  cat(uv, o.uv), cat(position, o.position), cat(triangle, o.triangle), cat(distance, o.distance);
  cat(time, o.time), cat(point_id, o.point_id), cat(pair, o.pair), cat(depth, o.depth), cat(wear, o.wear);
  cat(direction, o.direction);
  previous.reserve(previous.size() + o.previous.size());
  for (int32_t p : o.previous) previous.push_back(p < 0 ? -1 : p + base);
}

size_t Contacts::byte_size() const {
  return size() * (sizeof(glm::vec2) * 2 + sizeof(glm::vec3) + 4 * 8) + sizeof(Contacts);
}

bool Contacts::serialize(std::ostream& out) const {
  io::write_f64(out, threshold);
  io::write_pod_vector(out, uv), io::write_pod_vector(out, position), io::write_pod_vector(out, triangle);
  io::write_pod_vector(out, distance), io::write_pod_vector(out, time), io::write_pod_vector(out, point_id);
  io::write_pod_vector(out, pair), io::write_pod_vector(out, depth), io::write_pod_vector(out, wear);
  io::write_pod_vector(out, direction), io::write_pod_vector(out, previous);
  return true;
}

ValuePtr Contacts::read(std::istream& in) {
  auto c = std::make_shared<Contacts>();
  c->threshold = float(io::read_f64(in));
  io::read_pod_vector(in, c->uv);
  io::read_pod_vector(in, c->position);
  io::read_pod_vector(in, c->triangle);
  io::read_pod_vector(in, c->distance);
  io::read_pod_vector(in, c->time);
  io::read_pod_vector(in, c->point_id);
  io::read_pod_vector(in, c->pair);
  io::read_pod_vector(in, c->depth);
  io::read_pod_vector(in, c->wear);
  io::read_pod_vector(in, c->direction);
  io::read_pod_vector(in, c->previous);
  size_t n = c->uv.size();
  for (size_t m :
       {c->position.size(), c->triangle.size(), c->distance.size(), c->time.size(), c->point_id.size(),
        c->pair.size(), c->depth.size(), c->wear.size(), c->direction.size(), c->previous.size()})
    if (m != n) throw std::runtime_error("contacts arrays differ in length");
  return c;
}

std::string Contacts::summary() const { return fmt::format("{} contacts", size()); }

TEXGRAPH_REGISTER_VALUE("contacts", &Contacts::read);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
