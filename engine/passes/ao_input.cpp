#include "engine/passes/ao_input.hpp"

#include "engine/ao/view_position.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

const gpu::ShaderProgramDesc aoInputProgram = gpu::fullscreenProgram("ao_input", "ao_input.frag");

}  // namespace

std::vector<gpu::ShaderProgramDesc> aoInputShaderPrograms() { return {aoInputProgram}; }

void setAoInputUniforms(const gpu::Program& program, const glm::mat4& projection, glm::ivec2 size) {
  const glm::vec2 half = glm::vec2(size) * 0.5f;
  const glm::vec2 scale = half * glm::vec2(projection[0][0], projection[1][1]);
  program.set("aoScreenScale", scale);
  program.set("aoScreenOffset", half * (1.0f - glm::vec2(projection[2][0], projection[2][1])));
  program.set("aoInverseScreenScale", 1.0f / scale);
}

core::Result<graph::Texture> addAoInputPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const AoInputSources& sources) {
  if (!sources.depth.valid() || !sources.normals.valid())
    return core::fail("the AO input needs depth and normal textures");
  if (auto p = ao::reversedZProjection(sources.projection); !p)
    return core::prefixed(p.error(), "AO input: ");
  auto program = shaders.program(aoInputProgram);
  if (!program) return std::unexpected(program.error());

  struct AoInputData {
    graph::Texture depth, normals, decoded;
  };
  const auto& data = graph.addPass<AoInputData>(
      "ao input", graph::PassKind::aoInput,
      [&](graph::PassBuilder& b, AoInputData& d) {
        d.depth =
            b.read(sources.depth, {.format = gpu::TextureFormat::depth32f, .outputSize = true});
        d.normals =
            b.read(sources.normals, {.format = gpu::TextureFormat::rg16f, .outputSize = true});
        d.decoded = b.write(
            b.create("ao input", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba32f)));
      },
      [program = *program, projection = sources.projection](const AoInputData& d,
                                                            graph::PassResources& r) {
        r.framebuffer({d.decoded}).bind();
        glBindTextureUnit(0, r.texture(d.depth).id());
        glBindTextureUnit(1, r.texture(d.normals).id());
        program->set("projection", projection);
        program->use();
        r.drawFullscreenTriangle();
      });
  return data.decoded;
}

}  // namespace fovea::passes
