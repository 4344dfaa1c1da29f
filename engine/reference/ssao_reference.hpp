#pragma once
// The SSAO pass (shaders/ssao.frag) in plain C++ and double precision, for
// tests: the same kernel, noise, bias, range check and rejection, written
// separately from the shader.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/core/result.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

// How the ablations below set each sample's length (as a fraction of the radius).
enum class SsaoSampleLength {
  kernel,         // the kernel's own: 0.1 + 0.9·Φ₅(i)² (the shader's)
  uniformVolume,  // uniform in the volume of the shell [0.1, 1]: ∛(0.1³ + (1 − 0.1³)·Φ₅(i))
  radius,         // every sample at the radius: the end of its ray
};

// Ablations (docs/ssao.md "Where SSAO's error comes from"): each switches off
// or replaces one of the estimator's choices, in this CPU reference only
// (shaders/ssao.frag has none of them). The defaults are the shader's
// behaviour, bit for bit. `length` and `minElevationZ` re-derive sample i
// from its Halton index as ao::ssaoKernelSample does, so they assume the
// standard kernel (ao::ssaoKernel).
struct SsaoAblation {
  bool rangeCheck = true;    // false: an occluding sample counts fully at any depth difference
  bool tangentPlane = true;  // false: compare with the texel centre's depth
  // Samples firstSample … firstSample + N − 1 of the kernel (1: skip sample 0,
  // which lies on the normal at 0.1 of the radius); the kernel must hold them.
  int firstSample = 0;
  SsaoSampleLength length = SsaoSampleLength::kernel;
  // ≥ 0: directions re-derived cosine-weighted over z ∈ [minElevationZ, 1]
  // (0: the whole hemisphere); < 0: the kernel's own (z ≥ 0.15).
  double minElevationZ = -1.0;
};

struct SsaoReferenceSettings {
  double radiusM = 0.5;
  double biasM = 0.02;
  double biasDepthFactor = 0.005;
  int sampleCount = 32;  // ≤ kernel.size(); used where perPixelSampleCount is empty
  // Optional: a sample count per pixel (GL row order), e.g. GD-SSAO's N(E).
  std::span<const int> perPixelSampleCount;
  SsaoAblation ablation{};
  // The pass's per-frame rotation (passes::SsaoSettings::frameIndex): a pixel
  // with N < kernel size uses samples (f·N + j) mod kernel size and its noise
  // turned by f golden angles; N == kernel size is frame 0's.
  unsigned frameIndex = 0;
};

// AO per pixel in [0, 1] (1 = unoccluded), GL row order. Errors on a
// malformed G-buffer, projection, kernel or settings.
core::Result<std::vector<double>> ssaoReference(const GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                std::span<const glm::vec3> kernel,
                                                const ao::SsaoNoise& noise,
                                                const SsaoReferenceSettings& settings);

}  // namespace fovea::reference
