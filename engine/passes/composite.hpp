#pragma once
// The composite pass: the frame's last step, into an RGBA8 image whose values
// are already sRGB-encoded (write it to a PNG as it is).
//
//   final    exposure · lit through the Khronos PBR Neutral tone map
//            (toneMapNeutral in the shader; hue-preserving, the identity
//            less a 0.04 offset below 0.76, then a rational shoulder to 1),
//            then the sRGB transfer function. The exposure is fixed, or
//            automatic: the auto-exposure pass's 1 × 1 texture
//            (auto_exposure.hpp). AO is NOT applied here: the lighting pass
//            applied it (to the ambient term, by default).
//   ao       AO after the blur, as grey (value × 255, no transfer function)
//   ao-raw   AO before the blur, likewise
//   normals  view-space normal as n · 0.5 + 0.5 (no transfer function)
//   depth    linear depth as z / (z + depthScaleM), z = near / depth: 0 at
//            the eye, 0.5 at depthScaleM metres, 1 for sky (no transfer)
//   albedo   the albedo target, sRGB-encoded as it would be displayed
//
// The pass reads only the one input its view shows, so the graph culls what
// that view does not need ('normals' culls SSAO, blur and lighting).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/auto_exposure.hpp"

namespace fovea::passes {

enum class CompositeView { final, ao, aoRaw, normals, depth, albedo };

inline constexpr CompositeView allCompositeViews[] = {CompositeView::final, CompositeView::ao,
                                                      CompositeView::aoRaw, CompositeView::normals,
                                                      CompositeView::depth, CompositeView::albedo};

// "final", "ao", "ao-raw", "normals", "depth", "albedo".
const char* compositeViewName(CompositeView view);
std::optional<CompositeView> parseCompositeView(std::string_view name);

struct CompositeInputs {
  graph::Texture lit;       // final
  graph::Texture ao;        // ao: after the blur
  graph::Texture aoRaw;     // ao-raw: before the blur
  graph::Texture normals;   // RG16F octahedral
  graph::Texture depth;     // reversed-Z DEPTH32F
  graph::Texture albedo;    // RGBA8_SRGB
  graph::Texture exposure;  // final with automatic exposure: addAutoExposurePass's 1 × 1
  float nearM = 0.05f;      // for the depth view
};

struct CompositeSettings {
  CompositeView view = CompositeView::final;
  // A fixed exposure, or none: automatic (addDeferredFrame adds the pass
  // and hands its texture in as CompositeInputs::exposure).
  std::optional<float> exposure;
  AutoExposureSettings autoExposure;  // without a fixed exposure
  float depthScaleM = 10.0f;
};

struct CompositeOutputs {
  graph::Texture display;  // RGBA8, sRGB-encoded values
};

gpu::ShaderProgramDesc compositeProgram(CompositeView view, bool autoExposure = false);
std::vector<gpu::ShaderProgramDesc> compositeShaderPrograms();

// Errors when the view's input is missing ("view 'ao' needs an AO texture,
// and AO is off") or a setting is out of range.
core::Result<CompositeOutputs> addCompositePass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders,
                                                const CompositeInputs& inputs,
                                                const CompositeSettings& settings = {});

// A one-channel [0, 1] texture (R16F or R32F at the output size) shown as
// the AO view shows AO, as RGBA8: for other passes' debug views (the
// temporal accumulation's history weight).
core::Result<graph::Texture> addGrayViewPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                             graph::Texture gray);

}  // namespace fovea::passes
