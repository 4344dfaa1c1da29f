// Depth- and normal-aware 4×4 blur of the raw SSAO: the window [x−2, x+1] ×
// [y−2, y+1] holds each pixel of the 4×4 rotation tile exactly once, so on a
// surface the noise pattern averages out (the result is shifted by half a
// pixel). A neighbour's weight falls with its distance from the centre's
// tangent plane, relative to the centre's view depth (scale-free, and flat
// floors at grazing angles keep full weight), and with the angle between the
// normals. The centre always has weight 1, so a pixel whose neighbours are
// all rejected keeps its value. CPU twin: engine/reference/bilateral_blur_reference.cpp.
//
// Register blocking: each invocation blurs a BLOCK_WIDTH × BLOCK_HEIGHT block
// of pixels (1 to 4 each; the pass uses 4 × 4 in 8 × 8 groups). It fetches
// the block's (BLOCK_WIDTH + 3) × (BLOCK_HEIGHT + 3) window of the decoded AO
// input and the raw AO once, and computes each window texel's view position
// once; then each output weighs its 15 neighbours (bilateral_weights.glsl)
// with the arithmetic of the fragment blur this replaced, which decoded depth
// and normals itself. The AO input holds that blur's view z and normal bit for
// bit, and positions come from viewPositionFromViewZ as they did then (not
// ao_input.glsl's sparse form), so the output is identical to it.
//
// The window lives in local arrays indexed by constants only: the macros
// below unroll the loops, because llvmpipe keeps loops over the window
// rolled and then indexes the arrays per lane (5.7× slower). No shared
// memory either: llvmpipe reads it one lane at a time, while texelFetch is a
// vector gather (docs/ssao.md).
//
// With AO_RATE defined (multi-rate AO, ao_rate_tiles.glsl) the raw AO and
// the output are the grid of that rate, and each sample's depth, normal and
// view position are those of the render pixel it stands for (at rate 1 the
// pixel itself: the output equals this program without AO_RATE). Each work
// invocation blurs one 4 × 4 block of a listed tile (no loop: llvmpipe would
// keep the window's arrays in memory); samples of unlisted tiles are left
// unwritten.
#version 450 core
#include "ao_input.glsl"
#include "ao_rate_tiles.glsl"
#include "bilateral_weights.glsl"
#include "view_position.glsl"

#ifndef BLOCK_WIDTH
#define BLOCK_WIDTH 4
#endif
#ifndef BLOCK_HEIGHT
#define BLOCK_HEIGHT 4
#endif
#ifndef GROUP_WIDTH
#define GROUP_WIDTH 8
#endif
#ifndef GROUP_HEIGHT
#define GROUP_HEIGHT 8
#endif

layout(local_size_x = GROUP_WIDTH, local_size_y = GROUP_HEIGHT) in;
layout(binding = 0) uniform sampler2D rawAo;    // R16F
layout(binding = 1) uniform sampler2D aoInput;  // RGBA32F (view normal, view z; 0 for sky)
layout(binding = 0, r16f) uniform writeonly image2D blurredAo;
#ifdef AO_RATE
layout(binding = 2) uniform usampler2D aoRateTileList;
uniform int aoRateTileListCount;
#define SOURCE_PIXEL(q) aoRateRepresentative(q, AO_RATE, fullSize)
#else
#define SOURCE_PIXEL(q) (q)
#endif

uniform mat4 projection;
uniform float relativeDepthThreshold;  // plane distance / view depth giving weight 0
uniform float normalCosThreshold;      // cos of the normal angle giving weight 0

const int windowWidth = BLOCK_WIDTH + 3;
const int windowSize = windowWidth * (BLOCK_HEIGHT + 3);

// IF_COLUMN_n(x) / IF_ROW_n(x): x where the block has column / row n.
#if BLOCK_WIDTH < 1 || BLOCK_WIDTH > 4 || BLOCK_HEIGHT < 1 || BLOCK_HEIGHT > 4
#error "BLOCK_WIDTH and BLOCK_HEIGHT must be 1 to 4"
#endif
#if BLOCK_WIDTH > 1
#define IF_COLUMN_1(x) x
#else
#define IF_COLUMN_1(x)
#endif
#if BLOCK_WIDTH > 2
#define IF_COLUMN_2(x) x
#else
#define IF_COLUMN_2(x)
#endif
#if BLOCK_WIDTH > 3
#define IF_COLUMN_3(x) x
#else
#define IF_COLUMN_3(x)
#endif
#if BLOCK_HEIGHT > 1
#define IF_ROW_1(x) x
#else
#define IF_ROW_1(x)
#endif
#if BLOCK_HEIGHT > 2
#define IF_ROW_2(x) x
#else
#define IF_ROW_2(x)
#endif
#if BLOCK_HEIGHT > 3
#define IF_ROW_3(x) x
#else
#define IF_ROW_3(x)
#endif

// Window texel (i, j), counted from origin − 2. One outside the image is
// fetched at the nearest edge and marked unused.
#define LOAD(i, j)                                              \
  {                                                             \
    const int k = (j) * windowWidth + (i);                      \
    const ivec2 q = origin + ivec2((i) - 2, (j) - 2);           \
    const ivec2 c = clamp(q, ivec2(0), size - 1);               \
    texel[k] = texelFetch(aoInput, SOURCE_PIXEL(c), 0);         \
    ao[k] = texelFetch(rawAo, c, 0).r;                          \
    position[k] = viewPositionFromViewZ(SOURCE_PIXEL(q), vec2(fullSize), texel[k].w, projection); \
    used[k] = q == c && !isSkyTexel(texel[k]);                  \
  }
#define LOAD_ROW(j)                                                                    \
  LOAD(0, j) LOAD(1, j) LOAD(2, j) LOAD(3, j) IF_COLUMN_1(LOAD(4, j)) \
  IF_COLUMN_2(LOAD(5, j)) IF_COLUMN_3(LOAD(6, j))

// The neighbour at window index centre + offset of the output at `centre`
// (sky and outside neighbours weigh 0, which adds exactly nothing).
#define NEIGHBOUR(offset)                                                                       \
  {                                                                                             \
    const int k = centre + (offset);                                                            \
    const float depthWeight = bilateralDepthWeight(                                             \
        bilateralPlaneDistance(position[k], position[centre], normal), planeTolerance);         \
    const float normalWeight = bilateralNormalWeight(normal, texel[k].xyz, normalCosThreshold); \
    const float w = used[k] ? depthWeight * normalWeight : 0.0;                                 \
    sum += w * (used[k] ? ao[k] : 0.0);                                                         \
    weights += w;                                                                               \
  }
#define W windowWidth
// Block pixel (bx, by): its window [−2, +1]², the centre weight 1. A store
// outside the image has no effect.
#define OUTPUT(bx, by)                                                                  \
  {                                                                                     \
    const int centre = ((by) + 2) * windowWidth + (bx) + 2;                             \
    const vec3 normal = texel[centre].xyz;                                              \
    const float planeTolerance =                                                        \
        bilateralPlaneTolerance(relativeDepthThreshold, position[centre].z);            \
    float sum = ao[centre], weights = 1.0;                                              \
    NEIGHBOUR(-2 * W - 2) NEIGHBOUR(-2 * W - 1) NEIGHBOUR(-2 * W) NEIGHBOUR(-2 * W + 1) \
    NEIGHBOUR(-W - 2) NEIGHBOUR(-W - 1) NEIGHBOUR(-W) NEIGHBOUR(-W + 1)                 \
    NEIGHBOUR(-2) NEIGHBOUR(-1) NEIGHBOUR(1)                                            \
    NEIGHBOUR(W - 2) NEIGHBOUR(W - 1) NEIGHBOUR(W) NEIGHBOUR(W + 1)                     \
    const float blurred = isSkyTexel(texel[centre]) ? ao[centre] : sum / weights;       \
    imageStore(blurredAo, origin + ivec2(bx, by), vec4(blurred));                       \
  }
#define OUTPUT_ROW(by) \
  OUTPUT(0, by) IF_COLUMN_1(OUTPUT(1, by)) IF_COLUMN_2(OUTPUT(2, by)) IF_COLUMN_3(OUTPUT(3, by))

// The block of outputs at `origin` of a `size` grid (the AO input is fullSize).
void blurBlock(const ivec2 origin, const ivec2 size, const ivec2 fullSize) {
  vec4 texel[windowSize];  // view normal, view z
  vec3 position[windowSize];
  float ao[windowSize];
  bool used[windowSize];  // inside the image and not sky
  LOAD_ROW(0) LOAD_ROW(1) LOAD_ROW(2) LOAD_ROW(3)
  IF_ROW_1(LOAD_ROW(4)) IF_ROW_2(LOAD_ROW(5)) IF_ROW_3(LOAD_ROW(6))
  OUTPUT_ROW(0) IF_ROW_1(OUTPUT_ROW(1)) IF_ROW_2(OUTPUT_ROW(2)) IF_ROW_3(OUTPUT_ROW(3))
}

void main() {
  const ivec2 fullSize = textureSize(aoInput, 0);
#ifdef AO_RATE
  const ivec2 size = textureSize(rawAo, 0);
  // One invocation per 4 × 4 block of a listed tile, TILE_BLOCKS_SIDE² of
  // them a tile (fewer samples in a partial tile at the image's border).
  const int tileBlocks = TILE_BLOCKS_SIDE * TILE_BLOCKS_SIDE;
  const int invocation =
      int(gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * GROUP_WIDTH +
      int(gl_LocalInvocationID.x);
  const int index = invocation / tileBlocks;
  if (index >= aoRateTileListCount) return;
  const int block = invocation - index * tileBlocks;
  ivec2 lo, hi;
  aoRateTileSamples(aoRateListedTile(aoRateTileList, index), AO_RATE, fullSize, lo, hi);
  const ivec2 origin = lo + ivec2(block % TILE_BLOCKS_SIDE, block / TILE_BLOCKS_SIDE) *
                                ivec2(BLOCK_WIDTH, BLOCK_HEIGHT);
  if (any(greaterThanEqual(origin, hi))) return;
  blurBlock(origin, size, fullSize);
#else
  const ivec2 origin = ivec2(gl_GlobalInvocationID.xy) * ivec2(BLOCK_WIDTH, BLOCK_HEIGHT);
  const ivec2 size = fullSize;
  if (any(greaterThanEqual(origin, size))) return;
  blurBlock(origin, size, fullSize);
#endif
}
