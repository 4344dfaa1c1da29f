#include "engine/passes/gbuffer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/sampler.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/render/gpu_mesh.hpp"

namespace fovea::passes {
namespace {

// The base colour texture only changes albedo: without the albedo target
// every draw uses the untextured program.
gpu::ShaderProgramDesc gbufferProgram(bool textured, GBufferTargets targets) {
  gpu::ShaderProgramDesc desc{.name = textured ? "gbuffer_textured" : "gbuffer",
                              .vertexPath = "gbuffer.vert",
                              .fragmentPath = "gbuffer.frag"};
  if (textured) desc.defines.push_back({"TEXTURED", ""});
  if (targets != GBufferTargets::geometry) desc.defines.push_back({"ALBEDO", ""});
  if (targets == GBufferTargets::all) desc.defines.push_back({"SPECULAR", ""});
  return desc;
}

// What one draw needs at execute time, computed while the graph is built.
struct ResolvedDraw {
  const render::GpuMesh* mesh = nullptr;
  const gpu::Texture2D* texture = nullptr;  // textured variant only
  glm::mat4 modelView{1.0f};
  glm::mat4 normalMatrix{1.0f};  // upper 3x3: inverse transpose of modelView
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  float shininessEncoded = 0.0f;
};

struct GBufferState {
  std::vector<ResolvedDraw> untextured, textured;
  const gpu::Program* untexturedProgram = nullptr;
  const gpu::Program* texturedProgram = nullptr;
  glm::mat4 projection{1.0f};
  bool cullBackFaces = true;
  const gpu::Sampler* sampler = nullptr;  // render::GpuTextureRegistry's, outlives the frame
};

// Sets the G-buffer's fixed-function state and puts GL's defaults back
// afterwards, so fullscreen passes after it see no depth test or culling.
class GBufferStateScope {
 public:
  explicit GBufferStateScope(bool cullBackFaces) {
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
    // The sRGB targets (albedo, specular) are encoded on write only with this on.
    glEnable(GL_FRAMEBUFFER_SRGB);
    if (cullBackFaces) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glFrontFace(GL_CCW);
    }
  }
  ~GBufferStateScope() {
    glDisable(GL_CULL_FACE);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  }
  GBufferStateScope(const GBufferStateScope&) = delete;
  GBufferStateScope& operator=(const GBufferStateScope&) = delete;
};

void drawAll(const gpu::Program& program, const std::vector<ResolvedDraw>& draws,
             const GBufferState& state) {
  program.use();
  program.set("projection", state.projection);
  program.set("diffuseMap", 0);
  for (const ResolvedDraw& draw : draws) {
    program.set("modelView", draw.modelView);
    program.set("normalMatrix", draw.normalMatrix);
    program.set("diffuseColor", draw.diffuse);
    program.set("specularColor", draw.specular);
    program.set("shininessEncoded", draw.shininessEncoded);
    if (draw.texture) {
      glBindTextureUnit(0, draw.texture->id());
      state.sampler->bind(0);
    }
    draw.mesh->draw();
  }
  glBindSampler(0, 0);
}

ResolvedDraw resolve(const render::GpuDraw& draw, const glm::mat4& view) {
  ResolvedDraw resolved;
  resolved.mesh = draw.mesh;
  resolved.texture = draw.baseColor;
  // In double: a world matrix of scale 1e-3 or 1e4 keeps its digits through the inverse.
  const glm::dmat4 modelView = glm::dmat4(view) * glm::dmat4(draw.world);
  resolved.modelView = glm::mat4(modelView);
  resolved.normalMatrix = glm::mat4(glm::transpose(glm::inverse(glm::dmat3(modelView))));
  resolved.diffuse = draw.diffuse;
  resolved.specular = draw.specular;
  const float shininess = std::clamp(draw.shininess, 1.0f, 2048.0f);
  resolved.shininessEncoded = std::log2(shininess) / gbufferMaxShininessLog2;
  return resolved;
}

}  // namespace

std::vector<gpu::ShaderProgramDesc> gbufferShaderPrograms() {
  return {gbufferProgram(false, GBufferTargets::all), gbufferProgram(true, GBufferTargets::all),
          gbufferProgram(false, GBufferTargets::noSpecular),
          gbufferProgram(true, GBufferTargets::noSpecular),
          gbufferProgram(false, GBufferTargets::geometry)};
}

core::Result<GBufferOutputs> addGBufferPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const GBufferInputs& inputs,
                                            const GBufferSettings& settings) {
  auto state = std::make_shared<GBufferState>();
  state->projection = inputs.projection;
  state->cullBackFaces = settings.cullBackFaces;
  const GBufferTargets targets = settings.targets;
  const bool albedo = targets != GBufferTargets::geometry;
  for (const render::GpuDraw& draw : inputs.draws.draws)
    (draw.baseColor && albedo ? state->textured : state->untextured)
        .push_back(resolve(draw, inputs.view));
  // Only the variants this frame draws with are compiled.
  if (!state->untextured.empty()) {
    auto program = shaders.program(gbufferProgram(false, targets));
    if (!program) return std::unexpected(program.error());
    state->untexturedProgram = *program;
  }
  if (!state->textured.empty()) {
    if (!inputs.draws.baseColorSampler)
      return core::fail("g-buffer: ", state->textured.size(),
                        " draws have a base-colour texture but the draw list has no sampler "
                        "(render::uploadDraws sets it)");
    auto program = shaders.program(gbufferProgram(true, targets));
    if (!program) return std::unexpected(program.error());
    state->texturedProgram = *program;
    state->sampler = inputs.draws.baseColorSampler;
  }

  struct Data {
    graph::Texture depth, normals, albedo, specular;
  };
  using gpu::TextureFormat;
  const auto& data = graph.addPass<Data>(
      "gbuffer", graph::PassKind::gbuffer,
      [&](graph::PassBuilder& b, Data& d) {
        d.depth =
            b.write(b.create("depth", graph::TextureDesc::sameAsOutput(TextureFormat::depth32f)));
        d.normals =
            b.write(b.create("normals", graph::TextureDesc::sameAsOutput(TextureFormat::rg16f)));
        if (albedo)
          d.albedo = b.write(
              b.create("albedo", graph::TextureDesc::sameAsOutput(TextureFormat::rgba8_srgb)));
        if (targets == GBufferTargets::all)
          d.specular = b.write(
              b.create("specular", graph::TextureDesc::sameAsOutput(TextureFormat::rgba8_srgb)));
      },
      [state](const Data& d, graph::PassResources& r) {
        // Colour attachments in the fragment shader's location order.
        std::vector<graph::Texture> colors{d.normals};
        if (d.albedo.valid()) colors.push_back(d.albedo);
        if (d.specular.valid()) colors.push_back(d.specular);
        const gpu::Framebuffer& target = r.framebuffer(colors, d.depth);
        target.bind();
        GBufferStateScope scope(state->cullBackFaces);
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        for (GLint i = 0; i < GLint(colors.size()); ++i)
          glClearNamedFramebufferfv(target.id(), GL_COLOR, i, zero);
        const float sky = 0.0f;  // reversed Z: infinity
        glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &sky);
        if (state->untexturedProgram) drawAll(*state->untexturedProgram, state->untextured, *state);
        if (state->texturedProgram) drawAll(*state->texturedProgram, state->textured, *state);
        glBindVertexArray(0);
      });
  return GBufferOutputs{.depth = data.depth,
                        .normals = data.normals,
                        .albedo = data.albedo,
                        .specular = data.specular,
                        .drawCount = inputs.draws.draws.size(),
                        .culledCount = inputs.draws.culled};
}

}  // namespace fovea::passes
