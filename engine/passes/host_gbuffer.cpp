#include "engine/passes/host_gbuffer.hpp"

#include <cmath>
#include <memory>

#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

const gpu::ShaderProgramDesc depthProgram =
    gpu::fullscreenProgram("host_depth", "import/host_depth.frag");
const gpu::ShaderProgramDesc normalsProgram =
    gpu::fullscreenProgram("host_normals", "import/host_normals.frag");

struct Convert {
  graph::Texture input, output;
};

}  // namespace

std::vector<gpu::ShaderProgramDesc> hostGBufferShaderPrograms() {
  return {depthProgram, normalsProgram};
}

glm::mat4 reversedInfiniteFromHost(const glm::mat4& host, float nearM) {
  // x and y map as the host's (scale and off-centre terms); z gives
  // depth = near / (−z) with w = −z.
  glm::mat4 p(0.0f);
  p[0][0] = host[0][0];
  p[1][1] = host[1][1];
  p[2][0] = host[2][0];
  p[2][1] = host[2][1];
  p[2][3] = -1.0f;
  p[3][2] = nearM;
  return p;
}

core::Result<ImportedGBuffer> importHostGBuffer(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders,
                                                const HostGBuffer& host) {
  if (!host.depth.valid() || !host.normals.valid())
    return core::fail("host G-buffer: the depth and normal textures are both required");
  if (!(host.nearM > 0.0f) || !std::isfinite(host.nearM))
    return core::fail("host G-buffer: near plane ", host.nearM, "; expected a positive distance");
  if (host.depthConvention != HostDepth::reversedInfinite &&
      !(host.farM > host.nearM && std::isfinite(host.farM)))
    return core::fail("host G-buffer: far plane ", host.farM, "; expected finite and beyond near (",
                      host.nearM, ")");
  if (!(host.hostProjection[0][0] != 0.0f && host.hostProjection[1][1] != 0.0f))
    return core::fail("host G-buffer: the projection has a zero x or y scale");
  ImportedGBuffer out{.depth = host.depth,
                      .normals = host.normals,
                      .projection = reversedInfiniteFromHost(host.hostProjection, host.nearM)};

  if (host.depthConvention != HostDepth::reversedInfinite) {
    auto program = shaders.program(depthProgram);
    if (!program) return std::unexpected(program.error());
    const int convention = host.depthConvention == HostDepth::standardGl ? 0 : 1;
    out.depth =
        graph
            .addPass<Convert>(
                "import depth", graph::PassKind::gbuffer,
                [&](graph::PassBuilder& b, Convert& d) {
                  d.input = b.read(host.depth, {.outputSize = true});
                  d.output = b.write(b.create(
                      "depth", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::depth32f)));
                },
                [program = *program, convention, near = host.nearM, far = host.farM](
                    const Convert& d, graph::PassResources& r) {
                  r.framebuffer({}, d.output).bind();
                  glEnable(GL_DEPTH_TEST);
                  glDepthFunc(GL_ALWAYS);
                  glDepthMask(GL_TRUE);
                  glBindTextureUnit(0, r.texture(d.input).id());
                  program->set("convention", convention);
                  program->set("nearM", near);
                  program->set("farM", far);
                  program->use();
                  r.drawFullscreenTriangle();
                  glDepthFunc(GL_LESS);
                  glDisable(GL_DEPTH_TEST);
                })
            .output;
  }
  if (host.normalEncoding != HostNormals::octahedralView) {
    auto program = shaders.program(normalsProgram);
    if (!program) return std::unexpected(program.error());
    const int biased = host.normalEncoding == HostNormals::biasedUnorm ? 1 : 0;
    out.normals =
        graph
            .addPass<Convert>(
                "import normals", graph::PassKind::gbuffer,
                [&](graph::PassBuilder& b, Convert& d) {
                  d.input = b.read(host.normals, {.outputSize = true});
                  d.output = b.write(b.create(
                      "normals", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rg16f)));
                },
                [program = *program, biased, worldToView = host.worldToView](
                    const Convert& d, graph::PassResources& r) {
                  r.framebuffer({d.output}).bind();
                  glBindTextureUnit(0, r.texture(d.input).id());
                  program->set("biased", biased);
                  glProgramUniformMatrix3fv(program->id(), program->uniformLocation("worldToView"),
                                            1, GL_FALSE, &worldToView[0][0]);
                  program->use();
                  r.drawFullscreenTriangle();
                })
            .output;
  }
  return out;
}

}  // namespace fovea::passes
