#pragma once
// Render-graph passes that show the foveation model (issue 5, debug views):
// the per-pixel sample-count map N(E) (R32UI, also what GD-SSAO's "samples"
// output is), its heat map, the region-of-interest mask n(E) of the paper's
// Fig. 4, and the gaze point drawn over an image. Each is culled when no
// output uses it.
#include <vector>

#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

std::vector<gpu::ShaderProgramDesc> foveationViewShaderPrograms();

// The budget must be made for the graph's output size (its display's renderPx).
core::Result<graph::Texture> addSampleCountMapPass(graph::RenderGraph& graph,
                                                   gpu::ShaderLibrary& shaders,
                                                   const foveation::SampleBudget& budget);
core::Result<graph::Texture> addSampleHeatMapPass(graph::RenderGraph& graph,
                                                  gpu::ShaderLibrary& shaders,
                                                  graph::Texture sampleCounts, int minSamples,
                                                  int maxSamples);
core::Result<graph::Texture> addRoiMaskPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const foveation::SampleBudget& budget);
// Multi-rate AO's rate per tile (RGBA8; full red, half yellow, quarter
// blue) from MultiRateAoOutputs::tiles.
core::Result<graph::Texture> addAoRateTileViewPass(graph::RenderGraph& graph,
                                                   gpu::ShaderLibrary& shaders,
                                                   graph::Texture rateTiles, int tileSizePx);
// What the views show of a frame whose AO was uniform (full mode, or the
// gaze's full-quality fallback) or that has no data for a view: every pixel
// `samples` (R32UI at the output size, what addSampleHeatMapPass reads); one
// tile at `rate` standing for every tile (what addAoRateTileViewPass reads);
// one colour (RGBA8 at the output size: the ROI of a full-quality frame is
// all white).
core::Result<graph::Texture> addUniformSampleCountPass(graph::RenderGraph& graph, int samples);
core::Result<graph::Texture> addUniformRateTilesPass(graph::RenderGraph& graph, int rate);
core::Result<graph::Texture> addUniformColourPass(graph::RenderGraph& graph, glm::vec4 colour);
// image: RGBA8 display values; gazePx top-left origin. A gaze that is not a
// finite position draws nothing: the image comes back as it is.
core::Result<graph::Texture> addGazeOverlayPass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders, graph::Texture image,
                                                glm::dvec2 gazePx);

}  // namespace fovea::passes
