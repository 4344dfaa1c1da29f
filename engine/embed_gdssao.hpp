#pragma once
// Everything a host renderer needs to add GD-SSAO to its own frame, in one
// include (installed as <prefix>/include/fovea/engine/embed_gdssao.hpp;
// find_package(fovea) and fovea::engine put <prefix>/include/fovea on the
// include path). examples/embed_gdssao.cpp uses it; in short:
//
//   gpu::ShaderLibrary shaders;              // <prefix>/share/fovea/shaders, see docs/install.md
//   graph::Executor executor(context.info());
//   graph::RenderGraph graph({width, height});
//   auto gbuffer = passes::importHostGBuffer(graph, shaders, {...});  // the host's depth, normals
//   auto ao = passes::addGdSsaoPass(graph, shaders, {..., tracker.update(now), display}, settings);
//   graph.compile(executor.limits()); graph.execute(executor);
//
// Only the runtime modules: nothing of engine/reference or engine/image
// (the installed package has neither, and needs no Embree or OpenImageIO).
#include "engine/ao/ao_choice.hpp"                // AoEstimator, its names and parser
#include "engine/core/result.hpp"                 // Result<T>: every call that can fail
#include "engine/foveation/display_geometry.hpp"  // the viewer's display
#include "engine/foveation/fovea_gaze.hpp"        // the gaze the node reads
#include "engine/foveation/sample_budget.hpp"     // N(E) per pixel, on the CPU too
#include "engine/gaze/gaze_tracker.hpp"           // device + filter -> FoveaGaze per frame
#include "engine/gpu/context.hpp"                 // gpu::Context, ContextInfo
#include "engine/gpu/debug.hpp"                   // KHR_debug output
#include "engine/gpu/headless_context.hpp"        // EGL without a window
#include "engine/gpu/program.hpp"                 // ShaderLibrary
#include "engine/gpu/texture.hpp"                 // Texture2D::borrow for the host's textures
#include "engine/graph/executor.hpp"              // runs a compiled graph
#include "engine/graph/render_graph.hpp"          // RenderGraph, import, markOutput
#include "engine/passes/gd_ssao.hpp"              // addGdSsaoPass, GdSsaoSettings
#include "engine/passes/host_gbuffer.hpp"         // importHostGBuffer
