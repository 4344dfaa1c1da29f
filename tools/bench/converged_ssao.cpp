#include "tools/bench/converged_ssao.hpp"

#include "engine/ao/ssao_kernel.hpp"
#include "engine/core/parallel.hpp"
#include "engine/reference/bilateral_blur_reference.hpp"
#include "engine/reference/ssao_reference.hpp"

namespace fovea::tools {

core::Result<std::vector<double>> convergedSsao(const reference::GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                const passes::SsaoSettings& ssao,
                                                const passes::BilateralBlurSettings& blur,
                                                int samples, int threads) {
  constexpr int slice = ao::maxSsaoKernelSize;
  if (samples < slice || samples % slice != 0)
    return core::fail("converged SSAO: ", samples, " samples is not a multiple of ", slice);
  const int slices = samples / slice;
  reference::SsaoReferenceSettings settings;
  settings.radiusM = ssao.radiusM;
  settings.biasM = ssao.biasM;
  settings.biasDepthFactor = ssao.biasDepthFactor;
  settings.sampleCount = slice;
  const auto noise = ao::ssaoRotationNoise();
  std::vector<core::Result<std::vector<double>>> results(
      static_cast<std::size_t>(slices), core::fail("converged SSAO: slice not run"));
  core::parallelFor(static_cast<std::size_t>(slices), threads, [&](std::size_t s) {
    std::vector<glm::vec3> kernel(slice);
    for (int i = 0; i < slice; ++i)
      kernel[i] = ao::ssaoKernelSample(static_cast<int>(s) * slice + i);
    results[s] = reference::ssaoReference(gbuffer, projection, kernel, noise, settings);
  });
  std::vector<double> mean(gbuffer.depth.size(), 0.0);
  for (const auto& r : results) {
    if (!r) return std::unexpected(r.error());
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += (*r)[i] / slices;
  }
  reference::BilateralBlurReferenceSettings blurSettings;
  blurSettings.relativeDepthThreshold = blur.relativeDepthThreshold;
  blurSettings.normalThresholdDeg = blur.normalThresholdDeg;
  return reference::bilateralBlurReference(gbuffer, projection, mean, blurSettings);
}

}  // namespace fovea::tools
