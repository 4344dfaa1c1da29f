#include "engine/passes/lighting.hpp"

#include <cmath>
#include <memory>
#include <span>

#include "engine/gpu/buffer.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

constexpr GLuint pointLightBinding = 0;  // point_lights.glsl
constexpr GLuint tileListBinding = 1;    // lighting.frag's TileLights

struct LightingState {
  const gpu::Program* program = nullptr;
  PointLightBuffer pointLights;
  std::shared_ptr<TileLightLists> tileLists;
  int tileCapacity = 0;
  int tileSizePx = 0;
  std::vector<render::DirectionalLight> directional;
  glm::mat4 projection{1.0f};
  LightingSettings settings;
};

}  // namespace

gpu::ShaderProgramDesc lightingProgram(const LightingVariant& variant) {
  gpu::ShaderProgramDesc desc = gpu::fullscreenProgram("lighting", "lighting.frag");
  if (variant.ao) desc.defines.push_back({"AO", ""});
  if (variant.ao && variant.aoOnAllTerms) desc.defines.push_back({"AO_ALL_TERMS", ""});
  if (variant.pointLights) desc.defines.push_back({"POINT_LIGHTS", ""});
  if (variant.specular) desc.defines.push_back({"SPECULAR", ""});
  if (variant.pointLights && variant.tiledLights) desc.defines.push_back({"TILED_LIGHTS", ""});
  desc.defines.push_back({"MAX_DIRECTIONAL_LIGHTS", std::to_string(maxDirectionalLights)});
  return desc;
}

std::vector<gpu::ShaderProgramDesc> lightingShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  for (int bits = 0; bits < 32; ++bits) {
    const LightingVariant variant{.ao = (bits & 1) != 0,
                                  .aoOnAllTerms = (bits & 2) != 0,
                                  .pointLights = (bits & 4) != 0,
                                  .specular = (bits & 8) != 0,
                                  .tiledLights = (bits & 16) != 0};
    if (variant.aoOnAllTerms && !variant.ao) continue;  // the same program as without
    if (variant.tiledLights && !variant.pointLights) continue;
    programs.push_back(lightingProgram(variant));
  }
  for (auto& culling : lightCullingShaderPrograms()) programs.push_back(std::move(culling));
  return programs;
}

core::Result<LightingOutputs> addLightingPass(graph::RenderGraph& graph,
                                              gpu::ShaderLibrary& shaders,
                                              const LightingInputs& inputs,
                                              const LightingSettings& settings) {
  if (inputs.lights.directional.size() > static_cast<std::size_t>(maxDirectionalLights))
    return core::fail("lighting: ", inputs.lights.directional.size(),
                      " directional lights, at most ", maxDirectionalLights, " are supported");
  const LightingVariant variant{.ao = inputs.ao.valid(),
                                .aoOnAllTerms = settings.aoOnAllTerms,
                                .pointLights = !inputs.lights.points.empty(),
                                .specular = settings.specular,
                                .tiledLights = settings.lightCulling == LightCulling::tiled};
  auto program = shaders.program(lightingProgram(variant));
  if (!program) return std::unexpected(program.error());

  auto state = std::make_shared<LightingState>();
  state->program = *program;
  state->directional = inputs.lights.directional;
  state->projection = inputs.projection;
  state->settings = settings;
  LightTiles tiles;
  if (variant.pointLights) {
    state->pointLights = uploadPointLights(inputs.lights.points);
    if (variant.tiledLights) {
      auto culled = addLightCullingPass(
          graph, shaders,
          {.depth = inputs.depth, .projection = inputs.projection, .lights = state->pointLights},
          settings.culling);
      if (!culled) return std::unexpected(culled.error());
      tiles = *culled;
      state->tileLists = tiles.lists;
      state->tileCapacity = tiles.capacity;
      state->tileSizePx = tiles.tileSizePx;
    }
  }

  struct Data {
    graph::Texture depth, normals, albedo, specular, ao, tileCounts, lit;
  };
  const auto& data = graph.addPass<Data>(
      "lighting",
      [&](graph::PassBuilder& b, Data& d) {
        // Every input is read texel for texel at the output's size.
        using gpu::TextureFormat;
        d.depth = b.read(inputs.depth, {.format = TextureFormat::depth32f, .outputSize = true});
        d.normals = b.read(inputs.normals, {.format = TextureFormat::rg16f, .outputSize = true});
        d.albedo = b.read(inputs.albedo, {.outputSize = true});
        // Without the specular term the specular target is not read at all.
        if (settings.specular) d.specular = b.read(inputs.specular, {.outputSize = true});
        if (inputs.ao.valid()) d.ao = b.read(inputs.ao, {.outputSize = true});
        // Reading the counts is what keeps the cull pass alive (and culls it with this one).
        if (tiles.counts.valid())
          d.tileCounts = b.read(tiles.counts, {.format = gpu::TextureFormat::r32ui});
        d.lit =
            b.write(b.create("lit", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba16f)));
      },
      [state](const Data& d, graph::PassResources& r) {
        r.framebuffer({d.lit}).bind();
        const gpu::Program& shader = *state->program;
        shader.use();
        glBindTextureUnit(0, r.texture(d.depth).id());
        glBindTextureUnit(1, r.texture(d.normals).id());
        glBindTextureUnit(2, r.texture(d.albedo).id());
        if (d.specular.valid()) glBindTextureUnit(3, r.texture(d.specular).id());
        if (d.ao.valid()) glBindTextureUnit(4, r.texture(d.ao).id());
        if (state->pointLights.buffer)
          glBindBufferBase(GL_SHADER_STORAGE_BUFFER, pointLightBinding,
                           state->pointLights.buffer->id());
        if (d.tileCounts.valid()) {
          glBindTextureUnit(5, r.texture(d.tileCounts).id());
          glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tileListBinding,
                           state->tileLists->indices->id());
          shader.set("tileCapacity", static_cast<unsigned>(state->tileCapacity));
          shader.set("tileSizePx", state->tileSizePx);
        }

        const glm::mat4& p = state->projection;
        // View position from depth (engine convention: depth = near / −z):
        // z = −near/depth, x = −z·(ndc.x + P[2][0]) / P[0][0], y likewise.
        shader.set("projectionScale", glm::vec2(p[0][0], p[1][1]));
        shader.set("projectionOffset", glm::vec2(p[2][0], p[2][1]));
        shader.set("nearM", p[3][2]);
        shader.set("outputSize", glm::vec2(r.size(d.lit)));
        shader.set("ambient", state->settings.ambient);
        shader.set("skyColor", state->settings.skyColor);
        shader.set("minLightDistance", state->settings.minLightDistanceM);
        shader.set("pointLightCount", state->pointLights.count);
        shader.set("directionalCount", static_cast<int>(state->directional.size()));
        for (std::size_t i = 0; i < state->directional.size(); ++i) {
          shader.set(core::concat("directionalDirection[", i, "]"),
                     state->directional[i].directionView);
          shader.set(core::concat("directionalRadiance[", i, "]"), state->directional[i].radiance);
        }
        r.drawFullscreenTriangle();
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, pointLightBinding, 0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tileListBinding, 0);
      });
  return LightingOutputs{.lit = data.lit, .tiles = tiles};
}

}  // namespace fovea::passes
