#include "cache_key.h"

#include "texgraph/node.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE

Hash128 local_key(const ResolvedNode& node) {
  const NodeSpec& spec = node.type->spec;
  Hasher h;
  h.str(spec.type).u64(uint64_t(spec.version)).str(node.type->identity).str(node.params.dump());
  if (spec.hash_extra) h.str(spec.hash_extra(ParamView(node.params, spec, node.id)));
  return h.finish();
}

NodeKeyBuilder::NodeKeyBuilder(const ResolvedNode& node) : node_(node) {
  h_.u64(node.local_key.lo).u64(node.local_key.hi);
}

void NodeKeyBuilder::port(const std::string& name, size_t source_count) { h_.str(name).u64(source_count); }

void NodeKeyBuilder::source(const Hash128& source_key, const std::string& source_port) {
  h_.hash(source_key).str(source_port);
}

Hash128 NodeKeyBuilder::finish() {
  for (auto& f : node_.input_files) {
    auto fp = fingerprint_file(f);
    h_.str(f).u64(fp.size).u64(uint64_t(fp.mtime_ns));
  }
  return h_.finish();
}

Hash128 port_key(const Hash128& node_key, const std::string& port) {
  return Hasher().hash(node_key).str(port).finish();
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
