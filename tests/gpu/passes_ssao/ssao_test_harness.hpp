#pragma once
// Runs the SSAO and blur passes on a synthetic G-buffer through a real render
// graph and reads both AO textures back; and the statistics the tests print.
#include <functional>
#include <optional>
#include <vector>

#include "engine/gpu/program.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/bilateral_blur.hpp"
#include "engine/passes/gtao.hpp"
#include "engine/passes/ssao.hpp"
#include "engine/reference/gbuffer_view.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "tests/gpu/passes_ssao/synthetic_gbuffer.hpp"

namespace fovea::test {

struct AoImages {
  std::vector<float> raw, blurred;
};

class SsaoHarness {
 public:
  // Raw AO from the SSAO pass; blurred from the blur pass run on it. When
  // `rawOverride` is given the blur reads that instead of running SSAO.
  AoImages run(const SyntheticGBuffer& g, const passes::SsaoSettings& settings,
               const passes::BilateralBlurSettings& blur = {},
               const std::vector<float>* rawOverride = nullptr);
  // Raw AO from the horizon-based pass (addGtaoPass) on the same input.
  std::vector<float> runGtao(const SyntheticGBuffer& g, const passes::GtaoSettings& settings);
  gpu::ShaderLibrary& shaders() { return shaders_; }

 private:
  // Adds the estimator's pass on the decoded AO input; returns its raw AO.
  using AddEstimator =
      std::function<core::Result<graph::Texture>(graph::RenderGraph&, graph::Texture aoInput)>;
  // The AO input, the estimator (or `rawOverride` imported) and the blur.
  AoImages runChain(const SyntheticGBuffer& g, const AddEstimator& addEstimator,
                    const passes::BilateralBlurSettings& blurSettings,
                    const std::vector<float>* rawOverride);
  gpu::ShaderLibrary shaders_;
  graph::Executor executor_{glContextInfo()};
  static const gpu::ContextInfo& glContextInfo();
};

// The G-buffer's depth (DEPTH32F) and encoded normals (RG16F) as textures,
// uploaded, for a graph to import; nullopt (and a test failure) when they
// cannot be made.
struct GBufferTextures {
  gpu::Texture2D depth, normals;
};
std::optional<GBufferTextures> uploadGBuffer(const SyntheticGBuffer& g);

reference::GBufferView view(const SyntheticGBuffer& g);
reference::SsaoReferenceSettings referenceSettings(const passes::SsaoSettings& s);
std::vector<double> cpuSsao(const SyntheticGBuffer& g, const passes::SsaoSettings& s);

struct Difference {
  double maxAbs = 0, mean = 0, shareOver1Of255 = 0;
};
Difference compare(const std::vector<float>& gpu, const std::vector<double>& cpu);
std::vector<double> toDouble(const std::vector<float>& v);

}  // namespace fovea::test
