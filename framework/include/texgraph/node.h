#pragma once
// Declaring a node type: its ports, params and version (the single source of --describe, --schema
// and the README's node table), and the compute function that turns inputs and params into outputs.
//
//   static NodeSpec spec() { ... }   // declaration
//   compute(ComputeContext&)         // a thin adapter that calls a pure, unit-tested function
//   TEXGRAPH_REGISTER_NODE(spec(), compute);
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "texgraph/choice.h"
#include "texgraph/errors.h"
#include "texgraph/param_value.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

enum class ParamType {
  Bool,
  Int,
  Float,
  String,
  Enum,        // string, one of `choices`
  InputPath,   // a file the node reads; relative to the graph file; "builtin:NAME" allowed; its content is in
               // the key
  OutputPath,  // a file the node writes; relative to --out; must stay inside it unless allowed
  IntPair,     // [a, b], e.g. resolution or frame range
  FloatList,   // [x, y, ...] of any length (or `size` if > 0)
  StringList,  // a string or a list of strings (object names, globs)
  Json,        // anything; validated by the node itself
};

const char* param_type_name(ParamType t);

// Specs are declared with designated initializers, leaving out the fields they do not need; every member
// has an initializer so that leaving one out is not a missing-field-initializers warning.
//   {.name = "radius", .type = ParamType::Float, .default_value = 2.0, .doc = "...", .min = 0.0}
struct ParamSpec {
  std::string name{};
  ParamType type = ParamType::Float;
  ParamValue default_value{};  // null means required
  std::string doc{};
  std::optional<double> min{}, max{};  // inclusive bounds for numbers and each element of pairs/lists
  std::vector<std::string> choices{};  // Enum
  size_t size = 0;                     // FloatList: required length (0 = any)
  // InputPath: whether a value names several files rather than one (an OBJ sequence's '#' frames, an
  // image's <UDIM> tiles). Resolution checks that a single file exists and keys the node on it; the
  // files of a pattern are the node's to check and to key on (NodeSpec::hash_extra). Unset: one file.
  std::function<bool(const std::string&)> is_pattern{};
};

//   {.name = "image", .type = "image", .doc = "...", .required = false}
struct PortSpec {
  std::string name{};
  std::string type{};  // a Value::type_name() ("image", "number", a family's "contacts"...), or "any"
  std::string doc{};
  bool required = true;
  bool multi = false;  // accepts a list of sources
};

enum class CachePolicy {
  Disk,    // memory and disk (default)
  Memory,  // cheap or not serializable: in-process only
  None,    // never cached (always recomputed when needed)
};

class ComputeContext;
using ComputeFn = std::function<void(ComputeContext&)>;
class ParamView;
// Extra key material a node folds into its cache key (e.g. the content of files it reads that are not
// plain InputPath params, such as an OBJ sequence's frames). Default: none.
using HashExtraFn = std::function<std::string(const ParamView&)>;
// Checks a node's params together, before anything runs (e.g. a frame range whose first frame is after
// its last): throws NodeError(param, message), which graphrun reports as a graph error (exit 2) with the
// param's file and JSON pointer. Single-param limits belong in ParamSpec (min, max, choices).
using ParamCheckFn = std::function<void(const ParamView&)>;

// Declared as one designated initializer, fields in this order (see docs/embedding.md):
//   return {.type = "filter.box", .version = 2, .doc = "...", .inputs = {...}, .outputs = {...},
//           .params = {...}, .check_params = ...};
struct NodeSpec {
  std::string type{};  // "filter.box"
  int version = 1;     // bump when compute() changes its results: invalidates cached values
  std::string doc{};   // one paragraph
  std::vector<PortSpec> inputs{}, outputs{};
  std::vector<ParamSpec> params{};
  CachePolicy cache = CachePolicy::Disk;
  bool writes_files = false;  // its outputs are files: re-run if a written file is missing or changed
  HashExtraFn hash_extra{};
  ParamCheckFn check_params{};
  // Checks of the params against the node's inputs, cheap next to compute (selectors against the
  // scene): --dry-run computes what such a check reads, in memory, and runs it instead of compute.
  // Throws NodeError(param, ...), which a dry run reports as a graph error (exit 2).
  ComputeFn dry_run_check{};
};

// Read-only access to a node's resolved params (defaults filled in, paths resolved).
class ParamView {
 public:
  ParamView(const ParamValue& params, const NodeSpec& spec, std::string node_id)
      : params_(params), spec_(spec), node_id_(std::move(node_id)) {}
  // The view keeps a reference: a temporary (a json converted on the way in) would leave it dangling.
  ParamView(ParamValue&&, const NodeSpec&, std::string) = delete;
  const ParamValue& raw(const std::string& name) const;
  bool has(const std::string& name) const { return !params_[name].is_null(); }
  bool get_bool(const std::string& name) const { return raw(name).get<bool>(); }
  int64_t get_int(const std::string& name) const { return raw(name).get<int64_t>(); }
  double get_float(const std::string& name) const { return raw(name).get<double>(); }
  std::string get_string(const std::string& name) const { return raw(name).get<std::string>(); }
  // The value an Enum param's choice stands for. The graph's value was checked against the spec's choices
  // when the graph was resolved; a choice missing from `choices` (a spec that lists another table) throws
  // NodeError(name) rather than falling back to a default.
  template <class E, size_t N>
  E get_enum(const std::string& name, const Choice<E> (&choices)[N]) const {
    const std::string v = get_string(name);
    if (const E* e = find_choice(choices, v)) return *e;
    throw_unknown_choice(name, v);
  }
  std::pair<int64_t, int64_t> get_int_pair(const std::string& name) const;
  std::vector<double> get_floats(const std::string& name) const;
  std::vector<std::string> get_strings(
      const std::string& name) const;  // a single string becomes a list of one
  // Resolved path for InputPath/OutputPath params ("builtin:..." is returned unchanged).
  std::string get_path(const std::string& name) const { return get_string(name); }
  const std::string& node_id() const { return node_id_; }
  const NodeSpec& spec() const { return spec_; }
  const ParamValue& all() const { return params_; }  // an object

 private:
  [[noreturn]] void throw_unknown_choice(const std::string& name, const std::string& value) const;
  const ParamValue& params_;
  const NodeSpec& spec_;
  std::string node_id_;
};

// Thrown by a node's compute for a failure caused by its inputs or params; graphrun exits 3 and
// prints "<file>: node '<id>'[ param '<p>']: <message>".
class NodeError : public std::runtime_error {
 public:
  NodeError(std::string param, const std::string& message)
      : std::runtime_error(message), param_(std::move(param)) {}
  explicit NodeError(const std::string& message) : std::runtime_error(message) {}
  const std::string& param() const { return param_; }

 private:
  std::string param_;
};

class ComputeContext {
 public:
  virtual ~ComputeContext() = default;
  virtual const ParamView& params() const = 0;
  // The value on an input port (nullptr if an optional port is unconnected).
  virtual ValuePtr input(const std::string& port) const = 0;
  // All sources of a multi port, in the order the graph lists them.
  virtual std::vector<ValuePtr> inputs(const std::string& port) const = 0;
  virtual void set_output(const std::string& port, ValuePtr value) = 0;
  // Progress of this node in [0, 1]; cheap, call it as often as you like.
  virtual void progress(double fraction) = 0;
  // Says that the result is probably not what the user wants (zero contacts, frames past the animation, a
  // threshold that does not fit the part): the node goes on; the message, one line naming the params
  // involved, reaches stderr, --stats-json and EvalResult::warnings, and is replayed on cache hits.
  virtual void warn(std::string message) = 0;
  virtual bool cancelled() const = 0;
  void check_cancelled() const {
    if (cancelled()) throw CancelledError();
  }
  // Ceiling on pixels per image, checked by nodes before they allocate (throws NodeError naming the size).
  virtual void check_image_size(const std::string& param, int64_t width, int64_t height,
                                int64_t channels) const = 0;
  // Where relative OutputPath params were resolved against (the --out folder).
  virtual const std::filesystem::path& out_dir() const = 0;
  // The value on an input port as its producer made it: a LazyValue is not materialized (see value.h).
  virtual ValuePtr input_lazy(const std::string& port) const { return input(port); }
  // Bytes a node may allocate for one value or working set (--max-memory); nodes compare their estimate
  // with it before allocating, through check_memory().
  virtual uint64_t memory_budget() const { return UINT64_MAX; }
  // Throws NodeError(param) when `bytes` exceeds memory_budget(); see check_memory_budget.
  void check_memory(const std::string& param, double bytes, const std::string& what,
                    const std::string& lower) const;
  const std::string& node_id() const { return params().node_id(); }

  template <class T>
  std::shared_ptr<const T> input_as(const std::string& port) const {
    return std::dynamic_pointer_cast<const T>(input(port));
  }
};

// A plain number flowing along an edge (utility and test nodes).
class Number final : public Value {
 public:
  double value = 0;
  explicit Number(double v = 0) : value(v) {}
  std::string type_name() const override { return "number"; }
  size_t byte_size() const override { return sizeof(double); }
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
};

// The value of a file-writing node: which file it wrote and the file's fingerprint at that time.
class WrittenFiles final : public Value {
 public:
  struct File {
    std::string path;
    uint64_t size = 0;
    int64_t mtime_ns = 0;
  };
  std::vector<File> files;
  std::string type_name() const override { return "files"; }
  size_t byte_size() const override { return 64 * files.size(); }
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
  // True if every file still exists with the recorded size and mtime.
  bool still_on_disk() const;
};

// The files a file-writing node's value lists: a WrittenFiles, or a PartSet of them (every part's, in
// order). Empty for other values.
std::vector<WrittenFiles::File> written_files(const ValuePtr& value);

// Size and modification time of a file as it is now (size 0, mtime 0 if it does not exist).
WrittenFiles::File fingerprint_file(const std::string& path);

// Refuses a working set larger than the budget before it is allocated: throws NodeError(param,
// "<node_type> would need 11.6 GiB for <what>; lower <lower>, or raise --max-memory (budget 8.0 GiB)").
// `what` names the params that drive the size with their values ("resolution 2048x2048 x 256 frames"),
// `lower` the params to lower ("'resolution' or 'frames'").
void check_memory_budget(uint64_t budget, double bytes, const std::string& node_type,
                         const std::string& param, const std::string& what, const std::string& lower);
// The message of that refusal, or "" when `bytes` fits the budget: for kernels, which throw their own
// error type (they know no params).
std::string memory_refusal(uint64_t budget, double bytes, const std::string& node_type,
                           const std::string& what, const std::string& lower);
// "11.6 GiB", "512.0 MiB", "12.0 KiB".
std::string format_bytes(double bytes);

// How a host application's node type is registered.
struct HostTypeOptions {
  // The identity of the implementation, folded into every cache key of the type's nodes next to its type
  // name and version: a plug-in's version and build, or a hash of its code. Two host types of one name and
  // version with different salts never share cached values, and none shares the built-ins' values.
  std::string salt{};
  // Replaces a type already registered under this name (a built-in or an earlier registration). Without
  // it, registering an existing name throws std::invalid_argument.
  bool replace = false;
  // Lets the type's values into the disk cache, which graphrun and other processes share. Without it a
  // host type is cached in memory only (a declared CachePolicy::Disk acts as Memory). Needs a salt that
  // changes whenever compute's results do: values on disk outlive the process that made them.
  bool persist = false;
};

// Registers a node type of the host application; usable from graphs like a built-in one. Throws
// std::invalid_argument for a name already registered (unless options.replace), a spec without outputs,
// an unknown port type name, or persist without a salt. Graphs resolved before a replacement keep the
// type they resolved.
void register_node_type(NodeSpec spec, ComputeFn fn, const HostTypeOptions& options = {});

// The library's own node types (TEXGRAPH_REGISTER_NODE): their identity is the library's build id.
void register_builtin_node_type(NodeSpec spec, ComputeFn fn);

struct NodeTypeRegistrar {
  NodeTypeRegistrar(NodeSpec spec, ComputeFn fn) {
    register_builtin_node_type(std::move(spec), std::move(fn));
  }
};
#define TEXGRAPH_REGISTER_NODE(spec_expr, fn) \
  static ::texgraph::NodeTypeRegistrar TEXGRAPH_CONCAT(texgraph_node_reg_, __LINE__)(spec_expr, fn)

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
