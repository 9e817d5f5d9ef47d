#include "host_nodes.h"

#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

#include "texgraph/texgraph.h"

namespace api_test {

using namespace texgraph;

std::atomic<int>& scale_compute_calls() {
  static std::atomic<int> n{0};
  return n;
}

namespace {

NodeSpec scale_spec() {
  return {
      .type = "apitest.scale",
      .doc = "Multiplies every sample of an image by `factor`. Defined by the embedding tests.",
      .inputs = {{.name = "image", .type = "image", .doc = "image to scale"}},
      .outputs = {{.name = "image", .type = "image", .doc = "scaled image"}},
      .params = {{.name = "factor",
                  .type = ParamType::Float,
                  .default_value = 1.0,
                  .doc = "multiplier",
                  .min = 0.0,
                  .max = 1000.0},
                 {.name = "fail",
                  .type = ParamType::Bool,
                  .default_value = false,
                  .doc = "throw a NodeError about `factor` instead"}},
      .cache = CachePolicy::Memory,
  };
}

void scale_compute(ComputeContext& ctx) {
  ++scale_compute_calls();
  if (ctx.params().get_bool("fail")) throw NodeError("factor", "asked to fail");
  auto in = ctx.input_as<Image>("image");
  auto out = std::make_shared<Image>(*in);
  const float f = float(ctx.params().get_float("factor"));
  for (auto& t : out->tiles)
    for (float& v : t.buffer.pixels) v *= f;
  ctx.set_output("image", out);
}

NodeSpec write_spec() {
  return {
      .type = "apitest.write_text",
      .doc = "Writes the number on `in` to a text file. Defined by the embedding tests.",
      .inputs = {{.name = "in", .type = "number", .doc = "number to write"}},
      .outputs = {{.name = "files", .type = "files", .doc = "the file written"}},
      .params = {{.name = "path",
                  .type = ParamType::OutputPath,
                  .default_value = "value.txt",
                  .doc = "file to write, relative to the out folder"}},
      .writes_files = true,
  };
}

void write_compute(ComputeContext& ctx) {
  const std::string path = ctx.params().get_path("path");
  std::ofstream(path) << ctx.input_as<Number>("in")->value << "\n";
  auto files = std::make_shared<WrittenFiles>();
  files->files.push_back(fingerprint_file(path));
  ctx.set_output("files", files);
}

NodeSpec spin_spec() {
  return {
      .type = "apitest.spin",
      .doc = "Works until cancelled (checking the token every millisecond). Defined by the embedding tests.",
      .outputs = {{.name = "out", .type = "number", .doc = "never produced"}},
      .cache = CachePolicy::None,
  };
}

void spin_compute(ComputeContext& ctx) {
  for (;;) {
    ctx.check_cancelled();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

void register_host_nodes() {
  static std::once_flag once;
  std::call_once(once, [] {
    register_node_type(scale_spec(), scale_compute);
    register_node_type(write_spec(), write_compute);
    register_node_type(spin_spec(), spin_compute);
  });
}

}  // namespace api_test
