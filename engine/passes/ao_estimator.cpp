#include "engine/passes/ao_estimator.hpp"

namespace fovea::passes {

core::Result<graph::Texture> addAoEstimatorPass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders, const AoPlan& plan,
                                                const AoEstimatorInputs& inputs,
                                                const std::optional<AoRateGrid>& grid) {
  if (plan.estimator == AoEstimator::gtao) {
    const GtaoInputs gtao{
        .aoInput = inputs.aoInput, .projection = inputs.projection, .reduction = inputs.reduction};
    auto raw = grid ? addGtaoPassAtRate(graph, shaders, gtao, plan.gtao, *grid)
                    : addGtaoPass(graph, shaders, gtao, plan.gtao);
    if (!raw) return std::unexpected(raw.error());
    return raw->ao;
  }
  const SsaoInputs ssao{
      .aoInput = inputs.aoInput, .projection = inputs.projection, .reduction = inputs.reduction};
  auto raw = grid ? addSsaoPassAtRate(graph, shaders, ssao, plan.ssao, *grid)
                  : addSsaoPass(graph, shaders, ssao, plan.ssao);
  if (!raw) return std::unexpected(raw.error());
  return raw->ao;
}

}  // namespace fovea::passes
