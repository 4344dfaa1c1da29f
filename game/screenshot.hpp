#pragma once
// Reads a displayed RGBA8 texture, or what a framebuffer shows (the window
// with its HUD), back and writes it as an image (PNG/EXR by extension,
// through image::writeImage, which writes atomically).
#include <filesystem>

#include "engine/core/result.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/image/image_file.hpp"

namespace fovea::game {

image::Image8 readDisplay(const gpu::Texture2D& display);
core::Result<void> saveDisplay(const gpu::Texture2D& display, const std::filesystem::path& file);
core::Result<void> saveFramebuffer(const gpu::Framebuffer& framebuffer,
                                   const std::filesystem::path& file);

}  // namespace fovea::game
