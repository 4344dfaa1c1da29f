#include "engine/passes/auto_exposure.hpp"

#include <cmath>
#include <memory>

#include "engine/gpu/compute.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {

core::Result<void> validateAutoExposure(const AutoExposureSettings& settings) {
  const auto positive = [](float v) { return v > 0.0f && std::isfinite(v); };
  if (!positive(settings.key) || settings.key > 1.0f)
    return core::fail("automatic exposure: key ", settings.key,
                      " must lie in (0, 1] (0.18: the log-average maps to middle grey)");
  if (!positive(settings.minExposure) || !positive(settings.maxExposure) ||
      settings.minExposure > settings.maxExposure)
    return core::fail("automatic exposure: the clamp [", settings.minExposure, ", ",
                      settings.maxExposure, "] must be positive, finite and ordered");
  return {};
}

gpu::ShaderProgramDesc autoExposureProgram() {
  return {.name = "auto_exposure",
          .computePath = "auto_exposure.comp",
          .defines = {{"GRID", std::to_string(autoExposureGrid)}}};
}

core::Result<graph::Texture> addAutoExposurePass(graph::RenderGraph& graph,
                                                 gpu::ShaderLibrary& shaders, graph::Texture lit,
                                                 const AutoExposureSettings& settings) {
  if (!lit.valid()) return core::fail("automatic exposure: needs the lit image");
  if (auto ok = validateAutoExposure(settings); !ok) return std::unexpected(ok.error());
  auto program = shaders.program(autoExposureProgram());
  if (!program) return std::unexpected(program.error());

  struct Data {
    graph::Texture lit, exposure;
  };
  const auto& data = graph.addPass<Data>(
      "auto exposure", graph::PassKind::exposure,
      [&](graph::PassBuilder& b, Data& d) {
        d.lit = b.read(lit, {.outputSize = true});
        d.exposure = b.write(
            b.create("exposure", graph::TextureDesc::absolute(gpu::TextureFormat::r32f, 1, 1)));
      },
      [program = *program, settings](const Data& d, graph::PassResources& r) {
        program->use();
        glBindTextureUnit(0, r.texture(d.lit).id());
        gpu::bindImage(0, r.texture(d.exposure), gpu::ImageAccess::write);
        program->set("outputSize", r.outputSize());
        program->set("key", settings.key);
        program->set("minExposure", settings.minExposure);
        program->set("maxExposure", settings.maxExposure);
        program->set("delta", autoExposureDelta);
        // One work group of 256 (auto_exposure.comp) covers the whole grid.
        gpu::dispatchCovering(glm::ivec2(256, 1), glm::ivec2(256, 1));
        glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
      });
  return data.exposure;
}

}  // namespace fovea::passes
