// tinygltf decodes every image while it parses the file, before fovea sees
// the model; this loader reads the image's header first and refuses one too
// large to decode, then lets tinygltf's own (stb_image) decoder do the work.
#include <stb/stb_image.h>

#include "engine/scene/gltf_model.hpp"

namespace fovea::scene::gltf {
namespace {

std::string imageName(const tinygltf::Image& image, int index) {
  return describe("image", index, image.name.empty() ? image.uri : image.name);
}

bool refuseOrDecode(tinygltf::Image* image, int index, std::string* error, std::string* warning,
                    int requiredWidth, int requiredHeight, const unsigned char* bytes, int size,
                    void*) {
  int width = 0, height = 0, channels = 0;
  if (stbi_info_from_memory(bytes, size, &width, &height, &channels) == 0) {
    *error += core::concat(imageName(*image, index), ": not an image stb_image can read (",
                           stbi_failure_reason(), "); expected PNG or JPEG");
    return false;
  }
  const auto pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  if (width > kMaxImageSidePx || height > kMaxImageSidePx || pixels > kMaxImagePixels) {
    *error += core::concat(imageName(*image, index), ": declares ", width, "x", height,
                           " pixels; fovea accepts at most ", kMaxImageSidePx, " a side and ",
                           kMaxImagePixels, " pixels (8192x8192) in all");
    return false;
  }
  return tinygltf::LoadImageData(image, index, error, warning, requiredWidth, requiredHeight, bytes,
                                 size, nullptr);
}

}  // namespace

void refuseHugeImages(tinygltf::TinyGLTF& loader) {
  loader.SetImageLoader(refuseOrDecode, nullptr);
}

}  // namespace fovea::scene::gltf
