#pragma once
// Automatic exposure: the key value over the lit frame's log-average
// luminance (Reinhard et al. 2002, "Photographic tone reproduction"),
//
//   exposure = clamp(key / exp(mean over the grid of log(δ + Y)), min, max)
//
// with Y the Rec. 709 luminance of the linear RGB (NaN and negative → 0),
// δ = autoExposureDelta so that black pixels weigh in without taking −∞, and
// the grid autoExposureGrid × autoExposureGrid pixels at
// ((2i + 1) · size / (2 · grid)) in integer arithmetic (row 0 at the bottom,
// as GL fetches): 4096 fetches a frame at any resolution, so the pass costs
// the same at 720p and 8K. One work group of 256 invocations sums 16 samples
// each, then halves the sums in shared memory; invocation 0 writes the
// exposure into a 1 × 1 R32F texture that the composite pass reads.
//
// Each frame's exposure is its own: no adaptation over time, so a frame is
// reproducible from its inputs alone. The CPU twin is
// reference/auto_exposure.hpp, written separately.
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

inline constexpr int autoExposureGrid = 64;
inline constexpr float autoExposureDelta = 1e-4f;

struct AutoExposureSettings {
  float key = 0.18f;  // the log-average luminance maps to this (middle grey)
  // The clamp keeps a black or blinding frame's exposure finite.
  float minExposure = 1.0f / 64.0f;
  float maxExposure = 64.0f;
};

// "key 0.18 must lie in (0, 1]" and the like; the scene file and the passes
// check through it.
core::Result<void> validateAutoExposure(const AutoExposureSettings& settings);

gpu::ShaderProgramDesc autoExposureProgram();

// A 1 × 1 R32F texture holding the exposure of `lit` (RGBA16F, output size).
core::Result<graph::Texture> addAutoExposurePass(graph::RenderGraph& graph,
                                                 gpu::ShaderLibrary& shaders, graph::Texture lit,
                                                 const AutoExposureSettings& settings);

}  // namespace fovea::passes
