#include "engine/reference/converged_ssao.hpp"

#include "engine/ao/ssao_kernel.hpp"
#include "engine/core/parallel.hpp"

namespace fovea::reference {

core::Result<std::vector<double>> convergedSsao(const GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                const SsaoReferenceSettings& ssao,
                                                const BilateralBlurReferenceSettings& blur,
                                                int threads) {
  constexpr int slice = ao::maxSsaoKernelSize;
  const int samples = ssao.sampleCount;
  if (samples < slice || samples % slice != 0)
    return core::fail("converged SSAO: ", samples, " samples is not a multiple of ", slice);
  if (!ssao.perPixelSampleCount.empty())
    return core::fail("converged SSAO: takes one sample count for every pixel");
  const int slices = samples / slice;
  SsaoReferenceSettings settings = ssao;
  settings.sampleCount = slice;
  const auto noise = ao::ssaoRotationNoise();
  std::vector<core::Result<std::vector<double>>> results(
      static_cast<std::size_t>(slices), core::fail("converged SSAO: slice not run"));
  core::parallelFor(static_cast<std::size_t>(slices), threads, [&](std::size_t s) {
    std::vector<glm::vec3> kernel(slice);
    for (int i = 0; i < slice; ++i)
      kernel[i] = ao::ssaoKernelSample(static_cast<int>(s) * slice + i);
    results[s] = ssaoReference(gbuffer, projection, kernel, noise, settings);
  });
  std::vector<double> mean(gbuffer.depth.size(), 0.0);
  for (const auto& r : results) {
    if (!r) return std::unexpected(r.error());
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += (*r)[i] / slices;
  }
  return bilateralBlurReference(gbuffer, projection, mean, blur);
}

}  // namespace fovea::reference
