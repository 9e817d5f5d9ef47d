#pragma once
// A graph document (format 1, docs/graph-format.md): load it, inspect and set its parameters, and
// resolve it into a validated, ready-to-evaluate form. Every problem is collected into one GraphError.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "texgraph/errors.h"
#include "texgraph/hash128.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

inline constexpr int kGraphFormatVersion = 1;

struct Source {
  std::string node;
  std::string port;  // empty = the node's first output
};

struct NodeInstance {
  std::string id;
  std::string type;
  ParamValue params = ParamValue::object();  // as written in the file (plus bound parameters and --set)
  std::map<std::string, std::vector<Source>> inputs;
  std::string doc;
};

struct GraphParameter {
  std::string name;
  ParamValue default_value;
  ParamValue value;               // default unless set
  std::vector<std::string> bind;  // "node.param"
  std::string doc;
  std::optional<double> min, max;
  std::vector<ParamValue> choices;
};

// A node after resolution: params complete (defaults filled, paths resolved) and validated.
struct ResolvedNode {
  std::string id;
  const struct NodeType* type = nullptr;
  ParamValue params;                                                // an object
  std::vector<std::pair<std::string, std::vector<Source>>> inputs;  // in the spec's port order
  std::vector<std::string> input_files;  // resolved InputPath files (not builtin), fingerprinted into the key
  Hash128 local_key;  // the node alone: type, version, identity, params, hash_extra (docs/architecture.md)
};

struct ResolvedGraph {
  std::string file;                  // for messages
  std::filesystem::path out_dir;     // absolute
  std::vector<std::string> outputs;  // node ids
  std::map<std::string, ResolvedNode> nodes;
  std::vector<std::string> topo_order;  // every node, dependencies first
  bool allow_outside_out = false;
};

class Graph {
 public:
  // Throws GraphError (malformed JSON with line and column, unknown keys, bad structure...).
  static Graph load_file(const std::filesystem::path& path);
  // `name` is used in messages; relative paths resolve against `base_dir`.
  static Graph load_string(const std::string& text, const std::filesystem::path& base_dir,
                           const std::string& name = "<string>");

  const std::string& file() const { return file_; }
  const std::filesystem::path& base_dir() const { return base_dir_; }
  const std::string& description() const { return description_; }
  const std::map<std::string, GraphParameter>& parameters() const { return parameters_; }
  const std::map<std::string, NodeInstance>& nodes() const { return nodes_; }
  const std::vector<std::string>& outputs() const { return outputs_; }
  // Top-level keys starting with '_' (free for comments and tools, e.g. graphrun's "_wedge").
  const ParamValue& tool_keys() const { return tool_keys_; }

  // Sets a graph parameter (NAME) or any node param (node.param). Throws GraphError if the name is unknown
  // (with a did-you-mean). Value types and ranges are checked by resolve(). Problems with the value are
  // reported against `origin` (Diagnostic::file); by default the graph's file. A relative InputPath set
  // here is relative to the working folder.
  void set(const std::string& name, const ParamValue& value);
  void set(const std::string& name, const ParamValue& value, const std::string& origin);
  // "NAME=VALUE" as given to graphrun's --set (and reported as "--set"): VALUE parsed as JSON, or taken as
  // a bare string if it is not JSON.
  void set_assignment(const std::string& assignment);
  static ParamValue parse_set_value(const std::string& text);
  // Restricts evaluation to these nodes (default: the graph's outputs).
  void set_outputs(std::vector<std::string> outputs);

  // Validates everything and resolves params and paths. Throws GraphError listing every problem.
  ResolvedGraph resolve(const std::filesystem::path& out_dir, bool allow_outside_out = false) const;

 private:
  std::string file_;
  std::filesystem::path base_dir_;
  std::string description_;
  std::map<std::string, GraphParameter> parameters_;
  std::map<std::string, NodeInstance> nodes_;
  std::vector<std::string> outputs_;
  bool outputs_explicit_ = false;
  ParamValue tool_keys_ = ParamValue::object();
  ParamValue set_node_params_ = ParamValue::object();  // node.param overrides: {"node": {"param": value}}
  std::map<std::string, std::string> set_origins_;     // NAME or node.param -> what set it, for messages
  std::vector<Diagnostic> pending_;                    // problems found by set() that resolve() reports too
  friend class GraphLoader;
};

// Where the shipped graphs and resources live (next to an installed graphrun, or the source tree).
std::vector<std::filesystem::path> shipped_graph_dirs();
// A bare graph name: the working folder first, then the shipped graphs. Returns the input if not found.
std::filesystem::path find_graph_file(const std::string& name_or_path);

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
