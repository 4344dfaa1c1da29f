#pragma once
// The plan's estimator (AoPlan::estimator: hemisphere SSAO or GTAO) as one
// call, at the render resolution or on one rate's grid, with or without
// temporal accumulation's frame reduction: the one place the AO node and
// its rate grids choose between addSsaoPass and addGtaoPass.
#include <optional>

#include "engine/passes/ao_plan.hpp"

namespace fovea::passes {

struct AoEstimatorInputs {
  graph::Texture aoInput;      // addAoInputPass
  glm::mat4 projection{1.0f};  // reversed-Z infinite
  std::optional<AoFrameReduction> reduction = std::nullopt;
};

// The raw AO (R16F): at the render size, or on `grid` ("ssao rate N",
// "gtao rate N").
core::Result<graph::Texture> addAoEstimatorPass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders, const AoPlan& plan,
                                                const AoEstimatorInputs& inputs,
                                                const std::optional<AoRateGrid>& grid);

}  // namespace fovea::passes
