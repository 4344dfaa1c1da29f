// glTF materials (metallic-roughness) into Phong materials; images to RGBA8.
#include "engine/scene/gltf_model.hpp"

namespace fovea::scene::gltf {

core::Result<TextureData> convertImage(const Source& source, int index) {
  const auto& images = source.model.images;
  if (index < 0 || static_cast<std::size_t>(index) >= images.size()) {
    return core::fail(source.file, ": image ", index, " does not exist (", images.size(),
                      " images)");
  }
  const tinygltf::Image& image = images[index];
  const std::string what = describe("image", index, image.name.empty() ? image.uri : image.name);
  // tinygltf leaves the pixels empty (with a warning) when an external file
  // is missing, and fails the load when the bytes do not decode.
  if (image.image.empty() || image.width <= 0 || image.height <= 0) {
    return core::fail(source.file, ": ", what,
                      ": no pixels (the image file is missing or did not decode)");
  }
  const std::size_t channels = static_cast<std::size_t>(image.component);
  if (channels < 1 || channels > 4 || (image.bits != 8 && image.bits != 16)) {
    return core::fail(source.file, ": ", what, ": ", image.component, " channels of ", image.bits,
                      " bits, expected 1-4 channels of 8 or 16 bits");
  }
  const std::size_t bytesPerChannel = static_cast<std::size_t>(image.bits) / 8;
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  if (image.image.size() != pixels * channels * bytesPerChannel) {
    return core::fail(source.file, ": ", what, ": ", image.image.size(),
                      " bytes of pixels, expected ", pixels * channels * bytesPerChannel);
  }
  TextureData texture;
  texture.name = image.name.empty() ? image.uri : image.name;
  texture.width = image.width;
  texture.height = image.height;
  texture.rgba8.resize(pixels * 4);
  for (std::size_t p = 0; p < pixels; ++p) {
    // For 16-bit channels the high byte is the 8-bit value (little-endian).
    auto channel = [&](std::size_t c) {
      return image.image[(p * channels + c) * bytesPerChannel + (bytesPerChannel - 1)];
    };
    std::uint8_t* out = &texture.rgba8[p * 4];
    if (channels <= 2) {
      out[0] = out[1] = out[2] = channel(0);  // grey (+ alpha)
      out[3] = channels == 2 ? channel(1) : 255;
    } else {
      out[0] = channel(0);
      out[1] = channel(1);
      out[2] = channel(2);
      out[3] = channels == 4 ? channel(3) : 255;
    }
  }
  return texture;
}

core::Result<Material> convertMaterial(const Source& source, int index, int& baseColorImage) {
  baseColorImage = -1;
  const tinygltf::Material& material = source.model.materials[index];
  const std::string what = describe("material", index, material.name);
  const auto& pbr = material.pbrMetallicRoughness;
  glm::vec4 base{1.0f};
  if (!pbr.baseColorFactor.empty()) {
    if (pbr.baseColorFactor.size() != 4) {
      return core::fail(source.file, ": ", what, ": baseColorFactor has ",
                        pbr.baseColorFactor.size(), " numbers, expected 4");
    }
    for (int c = 0; c < 4; ++c) base[c] = static_cast<float>(pbr.baseColorFactor[c]);
  }
  Material result =
      phongFromMetallicRoughness(glm::vec3(base), static_cast<float>(pbr.metallicFactor),
                                 static_cast<float>(pbr.roughnessFactor));
  result.name = material.name;
  if (pbr.baseColorTexture.index >= 0) {
    const auto& textures = source.model.textures;
    const int t = pbr.baseColorTexture.index;
    if (static_cast<std::size_t>(t) >= textures.size()) {
      return core::fail(source.file, ": ", what, ": baseColorTexture ", t, " does not exist (",
                        textures.size(), " textures)");
    }
    if (pbr.baseColorTexture.texCoord != 0) {
      return core::fail(source.file, ": ", what, ": baseColorTexture uses TEXCOORD_",
                        pbr.baseColorTexture.texCoord, ", only TEXCOORD_0 is read");
    }
    baseColorImage = textures[t].source;
    if (baseColorImage < 0) {
      return core::fail(source.file, ": ", describe("texture", t, textures[t].name),
                        ": no source image");
    }
  }
  return result;
}

}  // namespace fovea::scene::gltf
