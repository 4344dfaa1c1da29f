#include "engine/passes/demo_frame.hpp"

#include <memory>

#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

const gpu::ShaderProgramDesc sceneProgram =
    gpu::fullscreenProgram("demo_scene", "demo/analytic_scene.frag");
const gpu::ShaderProgramDesc tonemapProgram =
    gpu::fullscreenProgram("demo_tonemap", "demo/tonemap.frag");

}  // namespace

std::vector<gpu::ShaderProgramDesc> demoFrameShaderPrograms() {
  return {sceneProgram, tonemapProgram};
}

core::Result<DemoFrameOutputs> addDemoFramePasses(graph::RenderGraph& graph,
                                                  gpu::ShaderLibrary& shaders, float exposure) {
  auto scene = shaders.program(sceneProgram);
  if (!scene) return std::unexpected(scene.error());
  auto tonemap = shaders.program(tonemapProgram);
  if (!tonemap) return std::unexpected(tonemap.error());

  struct SceneData {
    graph::Texture hdr;
  };
  const auto& sceneData = graph.addPass<SceneData>(
      "demo scene",
      [](graph::PassBuilder& b, SceneData& d) {
        d.hdr =
            b.write(b.create("hdr", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba16f)));
      },
      [program = *scene](const SceneData& d, graph::PassResources& r) {
        r.framebuffer({d.hdr}).bind();
        program->set("resolution", glm::vec2(r.size(d.hdr)));
        program->use();
        r.drawFullscreenTriangle();
      });

  struct TonemapData {
    graph::Texture hdr, display;
  };
  const auto& tonemapData = graph.addPass<TonemapData>(
      "tonemap",
      [&](graph::PassBuilder& b, TonemapData& d) {
        d.hdr = b.read(sceneData.hdr, {.outputSize = true});
        d.display = b.write(
            b.create("display", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba8)));
      },
      [program = *tonemap, exposure](const TonemapData& d, graph::PassResources& r) {
        r.framebuffer({d.display}).bind();
        glBindTextureUnit(0, r.texture(d.hdr).id());
        program->set("exposure", exposure);
        program->use();
        r.drawFullscreenTriangle();
      });
  return DemoFrameOutputs{.hdr = sceneData.hdr, .display = tonemapData.display};
}

}  // namespace fovea::passes
