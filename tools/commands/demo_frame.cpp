// `fovea demo-frame --out FILE.png [--size WxH] [--exposure E] [--graph FILE.dot]`:
// renders the demo frame headless through the render graph and writes it.
#include <cstdio>

#include "engine/core/file.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/readback.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/image/image_file.hpp"
#include "engine/passes/demo_frame.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;

core::Result<void> renderDemoFrame(const cli::Args& args) {
  const std::string out = args.valueOr("out", "out/demo.png");
  auto size = cli::parseSize(args.valueOr("size", "1280x720"), "--size");
  if (!size) return std::unexpected(size.error());
  const std::string exposureText = args.valueOr("exposure", "1.0");
  char* end = nullptr;
  const float exposure = std::strtof(exposureText.c_str(), &end);
  if (end == exposureText.c_str() || *end != '\0' || !(exposure > 0.0f))
    return core::fail("--exposure: expected a positive number, found \"", exposureText, "\"");
  const auto graphFile = args.value("graph");
  if (auto used = args.checkAllUsed(); !used) return used;

  auto context = gpu::createHeadlessContext({.debugContext = true});
  if (!context) return std::unexpected(context.error());
  gpu::enableDebugOutput();
  std::printf("context: %s\n", gpu::describe((*context)->info()).c_str());

  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  graph::RenderGraph frame({size->first, size->second});
  auto outputs = passes::addDemoFramePasses(frame, shaders, exposure);
  if (!outputs) return std::unexpected(outputs.error());
  frame.markOutput(outputs->display);
  if (auto compiled = frame.compile(executor.limits()); !compiled) return compiled;
  if (auto executed = frame.execute(executor); !executed) return executed;

  const gpu::Texture2D& display = frame.outputTexture(outputs->display);
  const image::Image8 picture{display.width(), display.height(), 4,
                              gpu::readRgba8(display, gpu::RowOrder::topFirst)};
  if (auto written = image::writeImage(out, picture); !written) return written;

  std::printf("%s", frame.dump().c_str());
  for (const auto& pass : executor.timings().passes)
    std::printf("pass %-12s %8.2f ms\n", pass.name.c_str(), pass.milliseconds);
  std::printf("timing mode: %s\n", gpu::timingModeName(executor.timings().mode));
  if (graphFile) {
    if (auto written = core::writeFileAtomic(*graphFile, frame.dumpGraphviz()); !written)
      return written;
    std::printf("graph: %s\n", graphFile->c_str());
  }
  std::printf("wrote %s (%dx%d)\n", out.c_str(), picture.width, picture.height);
  return {};
}

int runDemoFrame(const cli::Args& args) {
  if (auto done = renderDemoFrame(args); !done) return cli::reportError("demo-frame", done.error());
  return 0;
}

const cli::Registration registration{
    "demo-frame", "render the demo frame headless: --out FILE.png [--size WxH] [--graph FILE.dot]",
    runDemoFrame};

}  // namespace
