#include "engine/passes/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <span>

#include "engine/ao/ao_choice.hpp"
#include "engine/gpu/buffer.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

constexpr GLuint pointLightBinding = 0;  // point_lights.glsl
constexpr GLuint tileListBinding = 1;    // lighting.frag's TileLights
constexpr GLuint tileListUnit = 6;       // lighting.frag's tileLightList

bool hasSpotLight(const std::vector<render::PointLight>& lights) {
  // lighting.frag's test: a spot light has cosOuter ≥ −1.
  for (const render::PointLight& light : lights)
    if (light.cosOuter >= -1.0f) return true;
  return false;
}

struct LightingState {
  const gpu::Program* program = nullptr;
  int pointLightCount = 0;
  bool tileListTexture = false;  // the lists through a buffer texture, not an SSBO
  int tileCapacity = 0;
  int tileSizePx = 0;
  bool lightBlock = false;  // the lights bound as a uniform block, not an SSBO
  std::vector<render::DirectionalLight> directional;
  glm::mat4 projection{1.0f};
  float aoIntensity = 1.0f;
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
  if (variant.pointLights && variant.spotLights) desc.defines.push_back({"SPOT_LIGHTS", ""});
  if (variant.pointLights && variant.lightBlock)
    desc.defines.push_back({"POINT_LIGHT_BLOCK", std::to_string(maxUniformBlockLights)});
  if (variant.pointLights && variant.tiledLights && variant.tileListTexture)
    desc.defines.push_back({"TILE_LIST_TEXTURE", ""});
  if (variant.bottomTestedLoops) desc.defines.push_back({"BOTTOM_TESTED_LOOPS", ""});
  desc.defines.push_back({"MAX_DIRECTIONAL_LIGHTS", std::to_string(maxDirectionalLights)});
  return desc;
}

std::vector<gpu::ShaderProgramDesc> lightingShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  for (int bits = 0; bits < 512; ++bits) {
    const LightingVariant variant{.ao = (bits & 1) != 0,
                                  .aoOnAllTerms = (bits & 2) != 0,
                                  .pointLights = (bits & 4) != 0,
                                  .specular = (bits & 8) != 0,
                                  .tiledLights = (bits & 16) != 0,
                                  .spotLights = (bits & 32) != 0,
                                  .lightBlock = (bits & 64) != 0,
                                  .tileListTexture = (bits & 128) != 0,
                                  .bottomTestedLoops = (bits & 256) != 0};
    // Flags without the feature they qualify give the same program as without.
    if (variant.aoOnAllTerms && !variant.ao) continue;
    if (!variant.pointLights && (variant.tiledLights || variant.spotLights || variant.lightBlock))
      continue;
    if (variant.tileListTexture && !variant.tiledLights) continue;
    // The data paths (LightingPaths) are independent of AO and specular:
    // every AO and specular choice with the default paths (points only, and
    // with spots); the other paths (the baseline, the SSBO fallbacks) with
    // AO, specular and spots only, and without tiles only as the baseline.
    // That covers every define's code with and without it and keeps the
    // catalogue (and the glslang test) at 39 lighting variants, not 156.
    const bool defaultPaths =
        variant.bottomTestedLoops &&
        (!variant.pointLights ||
         (variant.lightBlock && (variant.tileListTexture || !variant.tiledLights)));
    if (!defaultPaths) {
      if (!(variant.ao && !variant.aoOnAllTerms && variant.specular)) continue;
      if (variant.pointLights && !variant.spotLights) continue;
      if (variant.pointLights && !variant.tiledLights &&
          (variant.lightBlock || variant.bottomTestedLoops))
        continue;
    }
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
  if (auto intensity = ao::checkAoIntensity(inputs.aoIntensity); !intensity)
    return core::fail("lighting: AO intensity: ", intensity.error().message);
  const auto& points = inputs.lights.points;
  const bool tiled = settings.lightCulling == LightCulling::tiled;
  const LightingPaths& paths = settings.paths;
  LightCullingSettings culling = settings.culling;
  // The lists' texels: tiles × capacity, as light_culling.cpp sizes them.
  const glm::ivec2 tileCount = lightTileCount(graph.outputSize(), culling.tileSizePx);
  const std::size_t listTexels =
      std::size_t(tileCount.x) * std::size_t(tileCount.y) *
      std::size_t(
          std::min<std::size_t>(points.size(), std::size_t(std::max(culling.maxLightsPerTile, 1))));
  const bool listTexture = tiled && !points.empty() && paths.tileListTexture &&
                           listTexels <= gpu::maxBufferTextureTexels();
  const LightingVariant variant{
      .ao = inputs.ao.valid(),
      .aoOnAllTerms = settings.aoOnAllTerms,
      .pointLights = !points.empty(),
      .specular = settings.specular,
      .tiledLights = tiled,
      .spotLights = !paths.spotCodeOnlyForSpots || hasSpotLight(points),
      .lightBlock = paths.uniformBlock && points.size() <= std::size_t(maxUniformBlockLights),
      .tileListTexture = listTexture,
      .bottomTestedLoops = paths.bottomTestedLoops};
  auto program = shaders.program(lightingProgram(variant));
  if (!program) return std::unexpected(program.error());

  auto state = std::make_shared<LightingState>();
  state->program = *program;
  state->directional = inputs.lights.directional;
  state->projection = inputs.projection;
  state->aoIntensity = inputs.aoIntensity;
  state->settings = settings;
  LightTiles tiles;
  PointLightBuffer pointLights;
  if (variant.pointLights) {
    // A uniform block is read to its declared size: the buffer is padded to it.
    pointLights = uploadPointLights(graph, points, variant.lightBlock ? maxUniformBlockLights : 0);
    state->pointLightCount = pointLights.count;
    state->lightBlock = variant.lightBlock;
    if (variant.tiledLights) {
      auto culled = addLightCullingPass(
          graph, shaders,
          {.depth = inputs.depth, .projection = inputs.projection, .lights = pointLights}, culling);
      if (!culled) return std::unexpected(culled.error());
      tiles = *culled;
      state->tileListTexture = variant.tileListTexture;
      state->tileCapacity = tiles.capacity;
      state->tileSizePx = tiles.tileSizePx;
    }
  }

  struct Data {
    graph::Texture depth, normals, albedo, specular, ao, tileCounts, lit;
    graph::Buffer pointLights, tileLists;
  };
  const auto& data = graph.addPass<Data>(
      "lighting", graph::PassKind::lighting,
      [&](graph::PassBuilder& b, Data& d) {
        // Every input is read texel for texel at the output's size.
        using gpu::TextureFormat;
        d.depth = b.read(inputs.depth, {.format = TextureFormat::depth32f, .outputSize = true});
        d.normals = b.read(inputs.normals, {.format = TextureFormat::rg16f, .outputSize = true});
        d.albedo = b.read(inputs.albedo, {.outputSize = true});
        // Without the specular term the specular target is not read at all.
        if (settings.specular) d.specular = b.read(inputs.specular, {.outputSize = true});
        if (inputs.ao.valid()) d.ao = b.read(inputs.ao, {.outputSize = true});
        // Reading the counts and lists is what keeps the cull pass alive (and
        // culls it with this one).
        if (tiles.counts.valid()) {
          d.tileCounts = b.read(tiles.counts, {.format = gpu::TextureFormat::r32ui});
          d.tileLists = b.read(tiles.lists);
        }
        if (pointLights.buffer.valid())
          d.pointLights =
              b.read(pointLights.buffer,
                     {.minSizeBytes = std::size_t(pointLights.count) * pointLightBytes});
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
        const GLenum lightTarget = state->lightBlock ? GL_UNIFORM_BUFFER : GL_SHADER_STORAGE_BUFFER;
        if (d.pointLights.valid())
          glBindBufferBase(lightTarget, pointLightBinding, r.buffer(d.pointLights).id());
        // The view over this frame's lists lives for this draw only (the pool
        // may hand the buffer to another pass next frame).
        std::optional<gpu::BufferTexture> listView;
        if (d.tileCounts.valid()) {
          glBindTextureUnit(5, r.texture(d.tileCounts).id());
          if (state->tileListTexture) {
            listView.emplace("tile light lists", r.buffer(d.tileLists), GL_R32UI);
            glBindTextureUnit(tileListUnit, listView->id());
          } else {
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tileListBinding, r.buffer(d.tileLists).id());
          }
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
        if (d.ao.valid()) shader.set("aoIntensity", state->aoIntensity);
        shader.set("minLightDistance", state->settings.minLightDistanceM);
        shader.set("pointLightCount", state->pointLightCount);
        shader.set("directionalCount", static_cast<int>(state->directional.size()));
        for (std::size_t i = 0; i < state->directional.size(); ++i) {
          shader.set(core::concat("directionalDirection[", i, "]"),
                     state->directional[i].directionView);
          shader.set(core::concat("directionalRadiance[", i, "]"), state->directional[i].radiance);
        }
        r.drawFullscreenTriangle();
        glBindBufferBase(lightTarget, pointLightBinding, 0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tileListBinding, 0);
        if (listView) glBindTextureUnit(tileListUnit, 0);
      });
  return LightingOutputs{.lit = data.lit, .tiles = tiles};
}

}  // namespace fovea::passes
