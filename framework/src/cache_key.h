#pragma once
// How a node's cache key is made, in one place. The key is a Merkle chain: a node's key hashes its
// local key (what the node is: type, version, resolved params, NodeSpec::hash_extra), the keys of its
// sources with their ports, and the size and modification time of every input file it reads. Equal keys
// mean equal results; any change upstream changes every key downstream of it.
#include <string>
#include <vector>

#include "texgraph/graph.h"
#include "texgraph/hash.h"

TEXGRAPH_BEGIN_NAMESPACE

// The part of the key that the node alone decides; Graph::resolve stores it in ResolvedNode::local_key.
Hash128 local_key(const ResolvedNode& node);

// Builds one node's key from its local key, its inputs and the files it reads.
class NodeKeyBuilder {
 public:
  explicit NodeKeyBuilder(const ResolvedNode& node);
  // Called once per input port, in ResolvedNode::inputs order, before its sources.
  void port(const std::string& name, size_t source_count);
  void source(const Hash128& source_key, const std::string& source_port);
  // Adds the fingerprints of the node's input files and returns the key.
  Hash128 finish();

 private:
  const ResolvedNode& node_;
  Hasher h_;
};

// The key of one output port of a node (a node with several outputs caches each under its own key).
Hash128 port_key(const Hash128& node_key, const std::string& port);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
