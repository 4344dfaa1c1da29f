#include "engine/passes/bilateral_blur.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "engine/ao/view_position.hpp"
#include "engine/gpu/compute.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

// Pixels per invocation and invocations per work group, chosen by
// measurement on llvmpipe (tests/bench/blur_cost, docs/ssao.md).
constexpr glm::ivec2 blockSize{4, 4};
constexpr glm::ivec2 groupSize{8, 8};

const gpu::ShaderProgramDesc blurProgram{
    .name = "bilateral_blur",
    .computePath = "bilateral_blur.comp",
    .defines = {{"BLOCK_WIDTH", std::to_string(blockSize.x)},
                {"BLOCK_HEIGHT", std::to_string(blockSize.y)},
                {"GROUP_WIDTH", std::to_string(groupSize.x)},
                {"GROUP_HEIGHT", std::to_string(groupSize.y)}}};

}  // namespace

std::vector<gpu::ShaderProgramDesc> bilateralBlurShaderPrograms() { return {blurProgram}; }

core::Result<BilateralBlurOutputs> addBilateralBlurPass(graph::RenderGraph& graph,
                                                        gpu::ShaderLibrary& shaders,
                                                        const BilateralBlurInputs& inputs,
                                                        const BilateralBlurSettings& settings) {
  if (!inputs.ao.valid() || !inputs.aoInput.valid())
    return core::fail("bilateral blur needs the raw AO and the decoded AO input textures");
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
    graph::Texture raw, aoInput, ao;
  };
  const auto& data = graph.addPass<BlurData>(
      "ao blur",
      [&](graph::PassBuilder& b, BlurData& d) {
        d.raw = b.read(inputs.ao, {.outputSize = true});
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        d.ao = b.write(b.create("ao", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f)));
      },
      [program = *program, projection = inputs.projection, settings, cosThreshold](
          const BlurData& d, graph::PassResources& r) {
        const glm::ivec2 size = r.size(d.ao);
        glBindTextureUnit(0, r.texture(d.raw).id());
        glBindTextureUnit(1, r.texture(d.aoInput).id());
        gpu::bindImage(0, r.texture(d.ao), gpu::ImageAccess::write);
        program->set("projection", projection);
        program->set("relativeDepthThreshold", settings.relativeDepthThreshold);
        program->set("normalCosThreshold", cosThreshold);
        program->use();
        gpu::dispatchCovering(size, groupSize * blockSize);
      });
  return BilateralBlurOutputs{data.ao};
}

}  // namespace fovea::passes
