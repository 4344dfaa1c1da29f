#include "engine/render/gpu_textures.hpp"

#include <algorithm>
#include <bit>
#include <span>

#include "engine/scene/scene_assets.hpp"

namespace fovea::render {

core::Result<const gpu::Texture2D*> GpuTextureRegistry::get(scene::TextureHandle handle,
                                                            const scene::SceneAssets& assets) {
  if (handle.index >= assets.textures.size())
    return core::fail("texture handle ", handle.index, " out of range (scene has ",
                      assets.textures.size(), " textures)");
  auto& textures = textures_[assets.id];
  if (handle.index >= textures.size()) textures.resize(handle.index + 1);
  auto& slot = textures[handle.index];
  if (slot) return slot.get();

  const scene::TextureData& data = assets.texture(handle);
  const std::size_t expected =
      static_cast<std::size_t>(std::max(data.width, 0)) * std::max(data.height, 0) * 4;
  if (data.width <= 0 || data.height <= 0 || data.rgba8.size() != expected)
    return core::fail("texture '", data.name, "': ", data.width, "x", data.height, " with ",
                      data.rgba8.size(), " bytes, expected ", expected, " (RGBA8)");
  // A full mip chain: minified base colour must not alias (the cathedral's
  // floor seen at grazing angles).
  const int levels = std::bit_width(static_cast<unsigned>(std::max(data.width, data.height)));
  auto texture = gpu::Texture2D::create(
      data.name.empty() ? "base colour texture" : data.name,
      {data.width, data.height,
       data.srgb ? gpu::TextureFormat::rgba8_srgb : gpu::TextureFormat::rgba8, levels});
  if (!texture) return std::unexpected(texture.error());
  texture->upload(std::as_bytes(std::span(data.rgba8)));
  glGenerateTextureMipmap(texture->id());
  slot = std::make_unique<gpu::Texture2D>(std::move(*texture));
  ++uploads_;
  return slot.get();
}

const gpu::Sampler& GpuTextureRegistry::sampler() {
  if (!sampler_)
    sampler_ = std::make_unique<gpu::Sampler>(
        "g-buffer base colour", gpu::SamplerDesc{GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT});
  return *sampler_;
}

}  // namespace fovea::render
