// tinygltf decodes every image while it parses the file, before fovea sees
// the model; this loader reads the image's header first and refuses one too
// large to decode, then lets tinygltf's own (stb_image) decoder do the work.
//
// PNG and JPEG (glTF's two image formats) are read here, so that the
// message gives the size the file declares even where stb_image's own header
// check gives up ("too large" above 2^30 bytes decoded, reported as "unknown
// image type"); other formats stb_image decodes are sized by stbi_info.
#include <stb/stb_image.h>

#include <algorithm>
#include <optional>

#include "engine/scene/gltf_model.hpp"

namespace fovea::scene::gltf {
namespace {

struct DeclaredSize {
  std::uint64_t width = 0, height = 0;
};

std::uint32_t bigEndian(const unsigned char* p, int bytes) {
  std::uint32_t value = 0;
  for (int i = 0; i < bytes; ++i) value = (value << 8) | p[i];
  return value;
}

// The IHDR chunk is the first, right after the 8-byte signature.
std::optional<DeclaredSize> pngSize(const unsigned char* bytes, std::size_t size) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size < 24 || !std::equal(kSignature, kSignature + 8, bytes)) return std::nullopt;
  if (!std::equal(bytes + 12, bytes + 16, "IHDR")) return std::nullopt;
  return DeclaredSize{bigEndian(bytes + 16, 4), bigEndian(bytes + 20, 4)};
}

// Walks the marker segments to the first start-of-frame (SOF0..SOF15 but
// DHT, JPG and DAC), which holds the height, then the width.
std::optional<DeclaredSize> jpegSize(const unsigned char* bytes, std::size_t size) {
  if (size < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) return std::nullopt;
  std::size_t at = 2;
  while (at + 4 <= size) {
    if (bytes[at] != 0xFF) return std::nullopt;
    const unsigned char marker = bytes[at + 1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    const std::size_t length = bigEndian(bytes + at + 2, 2);
    const bool frame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame) {
      if (at + 9 > size) return std::nullopt;
      return DeclaredSize{bigEndian(bytes + at + 7, 2), bigEndian(bytes + at + 5, 2)};
    }
    if (length < 2) return std::nullopt;
    at += 2 + length;
  }
  return std::nullopt;
}

std::string imageName(const tinygltf::Image& image, int index) {
  return describe("image", index, image.name.empty() ? image.uri : image.name);
}

bool refuseOrDecode(tinygltf::Image* image, int index, std::string* error, std::string* warning,
                    int requiredWidth, int requiredHeight, const unsigned char* bytes, int size,
                    void*) {
  const auto byteCount = static_cast<std::size_t>(std::max(size, 0));
  std::optional<DeclaredSize> declared = pngSize(bytes, byteCount);
  if (!declared) declared = jpegSize(bytes, byteCount);
  if (!declared) {
    int w = 0, h = 0, channels = 0;
    if (stbi_info_from_memory(bytes, size, &w, &h, &channels) == 0) {
      *error += core::concat(imageName(*image, index), ": not an image stb_image can read (",
                             stbi_failure_reason(), "); expected PNG or JPEG");
      return false;
    }
    declared = DeclaredSize{static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h)};
  }
  const std::uint64_t width = declared->width, height = declared->height;
  const std::uint64_t pixels = width * height;
  if (width > std::uint64_t(kMaxImageSidePx) || height > std::uint64_t(kMaxImageSidePx) ||
      pixels > kMaxImagePixels) {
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
