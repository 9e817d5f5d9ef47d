#pragma once
// One value per part of a scene: a texture set per scratchee, say. A node that produces several
// independent results of one kind (animation.sample with several scratchees) outputs a PartSet of
// them; every node downstream then runs once per part, unchanged:
//
//   - a node whose inputs carry PartSets is computed once per part, each time seeing on those
//     inputs that part's value (inputs that are not sets are shared); its outputs become PartSets
//     of the same parts, in the same order;
//   - the files it writes go into a folder per part: OutputPath "counts.exr" becomes
//     "<folder>/counts.exr" beside where it would have been;
//   - its warnings and errors name the part.
//
// Node kernels never see a PartSet: a graph with one part has no sets and runs exactly as before.
#include <string>
#include <vector>

#include "texgraph/value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

class PartSet final : public Value {
 public:
  struct Part {
    std::string name;    // as the user knows it: "knee", "material:Pad"
    std::string folder;  // where this part's files go under --out: one path component
    ValuePtr value;
  };
  std::vector<Part> parts;

  std::string type_name() const override { return "parts"; }
  size_t byte_size() const override;
  // Stores every part's value; false if one of them cannot be stored.
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
  // Whether two sets are of the same parts (names and folders, in order).
  bool same_parts(const PartSet& other) const;
};

// A folder name for each part name, usable as one path component on every file system: characters
// other than letters, digits, '.', '-' and '_' become '_'; a name that would repeat an earlier one
// gets "_2", "_3", ... appended.
std::vector<std::string> part_folders(const std::vector<std::string>& names);

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
