#pragma once
// Tiled light culling (Andersson 2011; Olsson et al. 2012), a compute pass
// the lighting pass adds before itself when the scene has point or spot
// lights (lighting.hpp). Per 16 × 16 screen tile (by default)
// it finds the nearest and farthest geometry in the depth texture and lists
// the lights whose range sphere reaches the tile's view-space volume; the
// lighting pass then shades each pixel with its tile's list only.
//
// Exact, not approximate: lighting's window saturate(1 − (d/r)⁴)² is 0 at and
// beyond the range, so a light that no pixel of a tile is within range of
// adds exactly 0 there, and leaving it out changes nothing. The test is
// conservative (the sphere against the tile's side planes and depth slab,
// and against its bounding box), with the range grown by
// `rangeMargin` × (range + the light's distance to the eye) against float
// rounding. A light with range 0 (unlimited) is listed in every tile that
// has geometry; spot lights are tested by their sphere (the cone is not
// used: conservative). Tiles of sky only list nothing.
//
// Lists: each tile has `capacity` = min(light count, maxLightsPerTile)
// entries in one SSBO, in ascending light order (so a tile's sum is the
// unculled sum less terms that are exactly 0). A tile whose lights do not fit
// is never shortened: its count is the overflow marker and lighting shades it
// with every light.
//
// The per-tile counts are a graph texture (R32UI, one texel per tile), the
// lists and the point lights graph buffers (the lights uploaded by the graph,
// uploadPointLights), all read by the lighting pass: when lighting is
// culled, nothing reads them and the graph culls this pass too. Lighting
// reads the lists as an SSBO or, on its cheap path on llvmpipe, through a
// buffer texture it makes over them.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/buffer.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/render/light_list.hpp"

namespace fovea::passes {

// Tile sizes the cull shader is built for. 16 × 16 is the default, measured
// in the cathedral at 1280 × 720 (docs/deferred.md): 8 × 8 lists 4% fewer
// lights for twice the cull cost, 32 × 32 lists 6% more.
inline constexpr int lightTileSizesPx[] = {8, 16, 32};
// The count a tile has in LightTiles::counts when its lights overflowed its list.
inline constexpr std::uint32_t tileLightsOverflow = 0xFFFFFFFFu;

// The frame's point and spot lights on the GPU (std430, shaders/include/point_lights.glsl).
struct PointLightBuffer {
  graph::Buffer buffer;  // uploaded by the graph when it executes
  int count = 0;
};
// Bytes one light takes in the buffer.
inline constexpr std::size_t pointLightBytes = 48;
// `paddedCount`: the buffer holds at least this many lights (zeros after the
// real ones), for a reader that declares a fixed-size array (a uniform block).
PointLightBuffer uploadPointLights(graph::RenderGraph& graph,
                                   std::span<const render::PointLight> lights, int paddedCount = 0);

struct LightCullingInputs {
  graph::Texture depth;  // DEPTH32F, reversed Z, at the output's size
  glm::mat4 projection{1.0f};
  PointLightBuffer lights;
};

struct LightCullingSettings {
  int tileSizePx = 16;  // one of lightTileSizesPx
  int maxLightsPerTile = 256;
  float rangeMargin = 1e-3f;  // the sphere grows by this × (range + distance to the eye)
};

struct LightTiles {
  graph::Texture counts;  // R32UI, tiles.x × tiles.y: lights listed, or tileLightsOverflow
  // The lists, uint indices: tile t's lights are entries [t·capacity,
  // t·capacity + count) with t = y · tiles.x + x (only those are written).
  graph::Buffer lists;
  glm::ivec2 tiles{0};
  int tileSizePx = 0;
  int capacity = 0;
};

glm::ivec2 lightTileCount(glm::ivec2 outputSize, int tileSizePx);
gpu::ShaderProgramDesc lightCullingProgram(int tileSizePx);
std::vector<gpu::ShaderProgramDesc> lightCullingShaderPrograms();

// Needs at least one light (the lighting pass adds it only then).
core::Result<LightTiles> addLightCullingPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                             const LightCullingInputs& inputs,
                                             const LightCullingSettings& settings = {});

// The list of one tile after the graph ran (tests, debugging; `lists` is
// the graph's output buffer for tiles.lists): the light indices, or every
// index when the tile overflowed.
std::vector<std::uint32_t> readTileLights(const LightTiles& tiles, const gpu::Buffer& lists,
                                          std::span<const std::uint32_t> counts, glm::ivec2 tile,
                                          int lightCount);

}  // namespace fovea::passes
