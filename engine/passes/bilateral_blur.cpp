#include "engine/passes/bilateral_blur.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include "engine/ao/view_position.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

const gpu::ShaderProgramDesc blurProgram =
    gpu::fullscreenProgram("bilateral_blur", "bilateral_blur.frag");

}  // namespace

std::vector<gpu::ShaderProgramDesc> bilateralBlurShaderPrograms() { return {blurProgram}; }

core::Result<BilateralBlurOutputs> addBilateralBlurPass(graph::RenderGraph& graph,
                                                        gpu::ShaderLibrary& shaders,
                                                        const BilateralBlurInputs& inputs,
                                                        const BilateralBlurSettings& settings) {
  if (!inputs.ao.valid() || !inputs.depth.valid() || !inputs.normals.valid())
    return core::fail("bilateral blur needs AO, depth and normal textures");
  if (!(settings.relativeDepthThreshold > 0.0f) || !std::isfinite(settings.relativeDepthThreshold))
    return core::fail("bilateral blur depth threshold ", settings.relativeDepthThreshold,
                      " is not a positive finite number");
  if (!(settings.normalThresholdDeg >= 1.0f && settings.normalThresholdDeg <= 180.0f))
    return core::fail("bilateral blur normal threshold ", settings.normalThresholdDeg,
                      " deg is outside [1, 180]");
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "bilateral blur: ");
  auto program = shaders.program(blurProgram);
  if (!program) return std::unexpected(program.error());

  const float cosThreshold = static_cast<float>(
      std::cos(static_cast<double>(settings.normalThresholdDeg) * std::numbers::pi / 180.0));
  struct BlurData {
    graph::Texture raw, depth, normals, ao;
  };
  const auto& data = graph.addPass<BlurData>(
      "ao blur",
      [&](graph::PassBuilder& b, BlurData& d) {
        d.raw = b.read(inputs.ao, {.outputSize = true});
        d.depth =
            b.read(inputs.depth, {.format = gpu::TextureFormat::depth32f, .outputSize = true});
        d.normals =
            b.read(inputs.normals, {.format = gpu::TextureFormat::rg16f, .outputSize = true});
        d.ao = b.write(b.create("ao", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f)));
      },
      [program = *program, projection = inputs.projection, settings, cosThreshold](
          const BlurData& d, graph::PassResources& r) {
        r.framebuffer({d.ao}).bind();
        glBindTextureUnit(0, r.texture(d.raw).id());
        glBindTextureUnit(1, r.texture(d.depth).id());
        glBindTextureUnit(2, r.texture(d.normals).id());
        program->set("projection", projection);
        program->set("relativeDepthThreshold", settings.relativeDepthThreshold);
        program->set("normalCosThreshold", cosThreshold);
        program->use();
        r.drawFullscreenTriangle();
      });
  return BilateralBlurOutputs{data.ao};
}

}  // namespace fovea::passes
