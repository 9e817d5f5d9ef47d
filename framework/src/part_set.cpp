#include "texgraph/part_set.h"

#include <algorithm>
#include <set>
#include <sstream>

TEXGRAPH_BEGIN_NAMESPACE

size_t PartSet::byte_size() const {
  size_t n = sizeof(*this);
  for (const Part& p : parts) n += p.name.size() + p.folder.size() + (p.value ? p.value->byte_size() : 0);
  return n;
}

bool PartSet::serialize(std::ostream& out) const {
  io::write_u64(out, parts.size());
  for (const Part& p : parts) {
    if (!p.value) return false;
    std::ostringstream element;
    if (!p.value->serialize(element)) return false;
    io::write_string(out, p.name);
    io::write_string(out, p.folder);
    io::write_string(out, p.value->type_name());
    io::write_string(out, element.str());
  }
  return true;
}

ValuePtr PartSet::read(std::istream& in) {
  const uint64_t n = io::read_u64(in);
  if (n > 100000) throw std::runtime_error("part set: implausible part count");
  auto set = std::make_shared<PartSet>();
  for (uint64_t k = 0; k < n; ++k) {
    Part p;
    p.name = io::read_string(in);
    p.folder = io::read_string(in);
    const std::string type = io::read_string(in);
    const ValueReader* reader = find_value_reader(type);
    if (!reader) throw std::runtime_error("part set: unknown value type '" + type + "'");
    std::istringstream element(io::read_string(in));
    p.value = (*reader)(element);
    set->parts.push_back(std::move(p));
  }
  return set;
}

std::string PartSet::summary() const {
  std::string s = std::to_string(parts.size()) + " parts";
  for (size_t k = 0; k < parts.size(); ++k)
    s += (k ? "; " : ": ") + parts[k].name + " " + (parts[k].value ? parts[k].value->summary() : "-");
  return s;
}

bool PartSet::same_parts(const PartSet& other) const {
  return std::equal(parts.begin(), parts.end(), other.parts.begin(), other.parts.end(),
                    [](const Part& a, const Part& b) { return a.name == b.name && a.folder == b.folder; });
}

std::vector<std::string> part_folders(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  std::set<std::string> taken;
  for (const std::string& name : names) {
    std::string f;
    for (char c : name) {
      const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '.' || c == '-' || c == '_';
      f += keep ? c : '_';
    }
    if (f.empty() || f.find_first_not_of('.') == std::string::npos) f = "part" + f;
    std::string unique = f;
    for (int k = 2; taken.count(unique); ++k) unique = f + "_" + std::to_string(k);
    taken.insert(unique);
    out.push_back(unique);
  }
  return out;
}

TEXGRAPH_REGISTER_VALUE("parts", &PartSet::read);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
