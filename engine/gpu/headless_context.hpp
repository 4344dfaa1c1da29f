#pragma once
// A headless OpenGL 4.5 core context through EGL: the Mesa surfaceless
// platform (no X server, no GPU: llvmpipe), or the EGL device platform where
// that is what the driver offers (NVIDIA). Rendering goes into framebuffers.
#include <memory>

#include "engine/gpu/context.hpp"

namespace fovea::gpu {

struct HeadlessOptions {
  bool debugContext = true;  // KHR_debug output works best in a debug context
};

core::Result<std::unique_ptr<Context>> createHeadlessContext(const HeadlessOptions& options = {});

}  // namespace fovea::gpu
