#pragma once
// What a kernel (a pure function a node adapter calls) throws when its input cannot be worked with: a
// message, and which of the kernel's own inputs is at fault as a value of the kernel's enum, never a
// node's param name. The adapter that called the kernel maps that input to its param or port
// (map_kernel_errors), so the kernel serves any node, and its tests call it without one.
//
//   enum class BakeInput { Mesh, Resolution };
//   using BakeError = KernelError<BakeInput>;
//   throw BakeError(BakeInput::Resolution, "must be between 1 and 65535 texels");  // in the kernel
//   map_kernel_errors<BakeInput>(param_of, [&] { return bake(...); });               // in the adapter
#include <stdexcept>
#include <string>
#include <utility>

#include "texgraph/export.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

template <class Input>
class KernelError : public std::runtime_error {
 public:
  KernelError(Input input, const std::string& message) : std::runtime_error(message), input_(input) {}
  Input input() const { return input_; }

 private:
  Input input_;
};

// Runs f(), turning a KernelError<Input> into NodeError(param_of(input), message): param_of gives the
// node's param (or port) name for each of the kernel's inputs.
template <class Input, class ParamOf, class F>
auto map_kernel_errors(ParamOf&& param_of, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const KernelError<Input>& e) {
    throw NodeError(std::string(param_of(e.input())), e.what());
  }
}

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
