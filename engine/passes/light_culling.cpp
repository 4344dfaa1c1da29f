#include "engine/passes/light_culling.hpp"

#include <algorithm>
#include <cassert>

#include "engine/gpu/compute.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

// std430 layout of `PointLight` in shaders/include/point_lights.glsl.
struct GpuPointLight {
  glm::vec4 positionRange;
  glm::vec4 radianceCosInner;
  glm::vec4 spotDirectionCosOuter;
};
static_assert(sizeof(GpuPointLight) == pointLightBytes);

constexpr GLuint pointLightBinding = 0;  // point_lights.glsl
constexpr GLuint tileListBinding = 1;    // light_culling.comp

struct CullingState {
  const gpu::Program* program = nullptr;
  int lightCount = 0;
  glm::ivec2 tiles{0};
  int tileSizePx = 0;
  int capacity = 0;
  glm::mat4 projection{1.0f};
  float rangeMargin = 0.0f;
};

}  // namespace

PointLightBuffer uploadPointLights(graph::RenderGraph& graph,
                                   std::span<const render::PointLight> lights, int paddedCount) {
  std::vector<GpuPointLight> packed;
  packed.reserve(std::max(lights.size(), std::size_t(std::max(paddedCount, 0))));
  for (const render::PointLight& light : lights)
    packed.push_back({glm::vec4(light.positionView, std::max(light.rangeM, 0.0f)),
                      glm::vec4(light.radiance, light.cosInner),
                      glm::vec4(light.spotDirectionView, light.cosOuter)});
  const int count = static_cast<int>(packed.size());
  if (count < paddedCount) packed.resize(std::size_t(paddedCount), GpuPointLight{});
  const auto bytes = std::as_bytes(std::span<const GpuPointLight>(packed));
  return {graph.uploadBuffer("point lights", std::vector<std::byte>(bytes.begin(), bytes.end())),
          count};
}

glm::ivec2 lightTileCount(glm::ivec2 outputSize, int tileSizePx) {
  return (outputSize + tileSizePx - 1) / tileSizePx;
}

gpu::ShaderProgramDesc lightCullingProgram(int tileSizePx) {
  return {.name = "light_culling",
          .computePath = "light_culling.comp",
          .defines = {{"TILE_SIZE", std::to_string(tileSizePx)}}};
}

std::vector<gpu::ShaderProgramDesc> lightCullingShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  for (int size : lightTileSizesPx) programs.push_back(lightCullingProgram(size));
  return programs;
}

core::Result<LightTiles> addLightCullingPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                             const LightCullingInputs& inputs,
                                             const LightCullingSettings& settings) {
  if (inputs.lights.count <= 0 || !inputs.lights.buffer.valid())
    return core::fail("light culling: no point or spot lights to cull");
  if (settings.maxLightsPerTile < 1)
    return core::fail("light culling: maxLightsPerTile is ", settings.maxLightsPerTile,
                      ", expected at least 1");
  if (std::ranges::find(lightTileSizesPx, settings.tileSizePx) == std::end(lightTileSizesPx))
    return core::fail("light culling: tile size ", settings.tileSizePx,
                      " px, expected 8, 16 or 32");
  auto program = shaders.program(lightCullingProgram(settings.tileSizePx));
  if (!program) return std::unexpected(program.error());

  auto state = std::make_shared<CullingState>();
  state->program = *program;
  state->lightCount = inputs.lights.count;
  state->tiles = lightTileCount(graph.outputSize(), settings.tileSizePx);
  state->tileSizePx = settings.tileSizePx;
  state->capacity = std::min(inputs.lights.count, settings.maxLightsPerTile);
  state->projection = inputs.projection;
  state->rangeMargin = settings.rangeMargin;
  const std::size_t entries =
      std::size_t(state->tiles.x) * std::size_t(state->tiles.y) * std::size_t(state->capacity);

  struct Data {
    graph::Texture depth, counts;
    graph::Buffer lights, lists;
  };
  const auto& data = graph.addPass<Data>(
      "light culling", graph::PassKind::lightCulling,
      [&](graph::PassBuilder& b, Data& d) {
        d.depth =
            b.read(inputs.depth, {.format = gpu::TextureFormat::depth32f, .outputSize = true});
        d.counts = b.write(b.create("tile light counts",
                                    graph::TextureDesc::absolute(gpu::TextureFormat::r32ui,
                                                                 state->tiles.x, state->tiles.y)));
        d.lights = b.read(inputs.lights.buffer,
                          {.minSizeBytes = std::size_t(state->lightCount) * pointLightBytes});
        d.lists = b.write(
            b.create("tile light lists", graph::BufferDesc{entries * sizeof(std::uint32_t)}));
      },
      [state](const Data& d, graph::PassResources& r) {
        const gpu::Program& shader = *state->program;
        shader.use();
        glBindTextureUnit(0, r.texture(d.depth).id());
        gpu::bindImage(0, r.texture(d.counts), gpu::ImageAccess::write);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, pointLightBinding, r.buffer(d.lights).id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tileListBinding, r.buffer(d.lists).id());
        const glm::mat4& p = state->projection;
        shader.set("projectionScale", glm::vec2(p[0][0], p[1][1]));
        shader.set("projectionOffset", glm::vec2(p[2][0], p[2][1]));
        shader.set("nearM", p[3][2]);
        shader.set("outputSize", r.outputSize());
        shader.set("tileCapacity", static_cast<unsigned>(state->capacity));
        shader.set("rangeMargin", state->rangeMargin);
        shader.set("pointLightCount", state->lightCount);
        // One invocation per tile, 8 × 8 tiles a group (light_culling.comp).
        gpu::dispatchCovering(state->tiles, glm::ivec2(8));
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, pointLightBinding, 0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, tileListBinding, 0);
        glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
      });
  return LightTiles{.counts = data.counts,
                    .lists = data.lists,
                    .tiles = state->tiles,
                    .tileSizePx = state->tileSizePx,
                    .capacity = state->capacity};
}

std::vector<std::uint32_t> readTileLights(const LightTiles& tiles, const gpu::Buffer& lists,
                                          std::span<const std::uint32_t> counts, glm::ivec2 tile,
                                          int lightCount) {
  const std::size_t index = std::size_t(tile.y) * std::size_t(tiles.tiles.x) + std::size_t(tile.x);
  assert(index < counts.size());
  std::vector<std::uint32_t> lights;
  if (counts[index] == tileLightsOverflow) {
    for (int i = 0; i < lightCount; ++i) lights.push_back(static_cast<std::uint32_t>(i));
    return lights;
  }
  lights.resize(counts[index]);
  if (!lights.empty())
    glGetNamedBufferSubData(
        lists.id(),
        static_cast<GLintptr>(index * std::size_t(tiles.capacity) * sizeof(std::uint32_t)),
        static_cast<GLsizeiptr>(lights.size() * sizeof(std::uint32_t)), lights.data());
  return lights;
}

}  // namespace fovea::passes
