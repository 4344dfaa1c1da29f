// `fovea demo-frame --out FILE.png [--size WxH] [--exposure E] [--graph FILE.dot]`:
// renders the demo frame headless through the render graph and writes it.
#include <cstdio>
#include <memory>
#include <optional>

#include "engine/core/file.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/readback.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/image/image_file.hpp"
#include "engine/passes/demo_frame.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;

struct Options {
  std::string out = "out/demo.png";
  glm::ivec2 size{1280, 720};
  float exposure = 1.0f;
  std::optional<std::string> graphFile;
};

core::Result<void> renderDemoFrame(const Options& o) {
  auto context = gpu::createHeadlessContext({.debugContext = true});
  if (!context) return std::unexpected(context.error());
  gpu::enableDebugOutput();
  std::printf("context: %s\n", gpu::describe((*context)->info()).c_str());

  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  graph::RenderGraph frame(o.size);
  auto outputs = passes::addDemoFramePasses(frame, shaders, o.exposure);
  if (!outputs) return std::unexpected(outputs.error());
  frame.markOutput(outputs->display);
  if (auto compiled = frame.compile(executor.limits()); !compiled) return compiled;
  if (auto executed = frame.execute(executor); !executed) return executed;

  const gpu::Texture2D& display = frame.outputTexture(outputs->display);
  const image::Image8 picture{display.width(), display.height(), 4,
                              gpu::readRgba8(display, gpu::RowOrder::topFirst)};
  if (auto written = image::writeImage(o.out, picture); !written) return written;

  std::printf("%s", frame.dump().c_str());
  executor.timer().finish();  // GPU queries: wait for the one frame's results
  // The only frame, so its times include compiling the shaders on first use.
  const gpu::FrameTimings& timings = executor.timings();
  const std::string which =
      gpu::describeTimedFrames({timings.frame}, 0) + ", shader compilation included";
  for (const auto& pass : timings.passes)
    std::printf("pass %-12s %8.2f ms  %s\n", pass.name.c_str(), pass.milliseconds, which.c_str());
  std::printf("timing mode: %s\n", gpu::timingModeName(timings.mode));
  if (o.graphFile) {
    if (auto written = core::writeFileAtomic(*o.graphFile, frame.dumpGraphviz()); !written)
      return written;
    std::printf("graph: %s\n", o.graphFile->c_str());
  }
  std::printf("wrote %s (%dx%d)\n", o.out.c_str(), picture.width, picture.height);
  return {};
}

cli::Run declareDemoFrame(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--out", o->out, "the image to write")->type_name("FILE.png");
  cli::addSize(app, "--size", o->size, "the frame's size in pixels");
  cli::addPositiveNumber(app, "--exposure", o->exposure, std::numeric_limits<double>::infinity(),
                         "the tone mapper's exposure", "E");
  app.add_option("--graph", o->graphFile, "also write the render graph as Graphviz")
      ->type_name("FILE.dot");
  return [o](const std::string&) {
    if (auto done = renderDemoFrame(*o); !done) return cli::reportError("demo-frame", done.error());
    return 0;
  };
}

const cli::Registration registration{"demo-frame", "render the demo frame headless",
                                     declareDemoFrame};

}  // namespace
