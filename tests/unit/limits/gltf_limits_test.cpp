// glTF inputs that declare far more than they hold: the importer refuses
// each with a message before it allocates what was declared, and stays
// within a few hundred MB (bounded_memory.hpp).
#include <zlib.h>

#include <cstdint>
#include <cstring>

#include "engine/ecs/world.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/gltf_model.hpp"
#include "engine/scene/scene_assets.hpp"
#include "tests/unit/limits/bounded_memory.hpp"
#include "tests/unit/limits/scratch.hpp"

namespace fovea::scene {
namespace {

using limits_test::writeScratch;

void appendU32(std::string& out, std::uint32_t value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);  // glb is little-endian, so is x86
  out.append(bytes, 4);
}

void appendU32BigEndian(std::string& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((value >> shift) & 0xff);
}

// A .glb of the JSON chunk and, when given, a BIN chunk (each padded to 4).
std::string glb(std::string json, std::string bin = {}) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out;
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  appendU32(out, 0x46546C67);
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(total));
  appendU32(out, static_cast<std::uint32_t>(json.size()));
  appendU32(out, 0x4E4F534A);
  out += json;
  if (!bin.empty()) {
    appendU32(out, static_cast<std::uint32_t>(bin.size()));
    appendU32(out, 0x004E4942);
    out += bin;
  }
  return out;
}

// The 8-byte signature and an IHDR chunk (with its CRC) of a width x height
// RGBA8 PNG: all a decoder reads before it allocates the pixels.
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
  std::string chunk = "IHDR";
  appendU32BigEndian(chunk, width);
  appendU32BigEndian(chunk, height);
  chunk +=
      std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, no filter, no interlace
  std::string png = "\x89PNG\r\n\x1a\n";
  appendU32BigEndian(png, 13);
  png += chunk;
  appendU32BigEndian(
      png, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(chunk.data()),
                                            static_cast<uInt>(chunk.size()))));
  return png;
}

// A whole 2 x 2 RGBA8 PNG: IHDR, one IDAT (each row a filter byte 0 and its
// pixels), IEND.
std::string smallPng() {
  const auto chunk = [](const std::string& kind, const std::string& data) {
    std::string out;
    appendU32BigEndian(out, static_cast<std::uint32_t>(data.size()));
    const std::string body = kind + data;
    out += body;
    appendU32BigEndian(
        out, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()),
                                              static_cast<uInt>(body.size()))));
    return out;
  };
  std::string header;
  appendU32BigEndian(header, 2);
  appendU32BigEndian(header, 2);
  header += std::string("\x08\x06\x00\x00\x00", 5);
  // Row 0: red, green; row 1: blue, white (a NUL inside, hence the lengths).
  const std::string rows(
      "\x00\xff\x00\x00\xff\x00\xff\x00\xff"
      "\x00\x00\x00\xff\xff\xff\xff\xff\xff",
      18);
  std::string packed(compressBound(static_cast<uLong>(rows.size())), '\0');
  uLongf packedSize = static_cast<uLongf>(packed.size());
  compress(reinterpret_cast<Bytef*>(packed.data()), &packedSize,
           reinterpret_cast<const Bytef*>(rows.data()), static_cast<uLong>(rows.size()));
  packed.resize(packedSize);
  return "\x89PNG\r\n\x1a\n" + chunk("IHDR", header) + chunk("IDAT", packed) + chunk("IEND", "");
}

// A .glb whose only content is one image of `bytes`, embedded.
std::string glbWithImage(const std::string& bytes, const std::string& mimeType,
                         const std::string& name = "") {
  const std::string size = std::to_string(bytes.size());
  return glb(R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": )" + size +
                 R"(}], "bufferViews": [{"buffer": 0, "byteLength": )" + size +
                 R"(}], "images": [{"bufferView": 0, "mimeType": ")" + mimeType + "\"" +
                 (name.empty() ? "" : R"(, "name": ")" + name + "\"") + "}]}",
             bytes);
}

std::string importError(const std::filesystem::path& file) {
  ecs::World world;
  SceneAssets assets;
  auto imported = importGltf(file, world, assets);
  return imported ? std::string() : imported.error().message;
}

// 2^31 positions without a bufferView (zeros, as the spec allows): nothing in
// the file bounds the count, 24 GiB if allocated.
TEST(GltfLimits, AccessorOf2To31VerticesIsRefusedBeforeAllocating) {
  const auto file = writeScratch("huge_accessor.glb", glb(R"({
    "asset": {"version": "2.0"},
    "scenes": [{"nodes": [0]}], "scene": 0,
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"componentType": 5126, "count": 2147483648, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 1]}]})"));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [&] { return importError(file); },
      "declares 2147483648 elements; fovea accepts at most 16777216 per accessor");
}

// The same count over a real but tiny bufferView: the range check comes first.
TEST(GltfLimits, AccessorLargerThanItsBufferViewIsRefusedBeforeAllocating) {
  const auto file = writeScratch("overlong_accessor.glb", glb(R"({
    "asset": {"version": "2.0"},
    "scenes": [{"nodes": [0]}], "scene": 0,
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 16000000, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 1]}]})",
                                                              std::string(36, '\0')));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT([&] { return importError(file); },
                                        "16000000 elements of 12 bytes");
}

// An embedded PNG whose header says 65536 x 65536 (16 GiB as RGBA8):
// tinygltf decodes images while it parses, so fovea's loader reads the
// header and refuses first.
TEST(GltfLimits, Image65536SquaredIsRefusedFromItsHeader) {
  const std::string png = pngHeader(65536, 65536);
  const auto file = writeScratch("huge_image.glb", glbWithImage(png, "image/png", "wall"));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [&] { return importError(file); },
      "image 0 (\"wall\"): declares 65536x65536 pixels; fovea accepts at most 16384 a side");
}

// A baseline JPEG's start of frame saying 65535 x 65535 (the most its
// 16-bit fields hold), after an APP0 segment the reader has to step over.
TEST(GltfLimits, Jpeg65535SquaredIsRefusedFromItsHeader) {
  const std::string jpeg(
      "\xFF\xD8"                                                      // start of image
      "\xFF\xE0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00"  // APP0
      "\xFF\xC0\x00\x11\x08\xFF\xFF\xFF\xFF\x03"                      // SOF0: 8 bits, h, w, 3
      "\x01\x22\x00\x02\x11\x01\x03\x11\x01",
      2 + 18 + 10 + 9);
  const auto file = writeScratch("huge_image_jpeg.glb", glbWithImage(jpeg, "image/jpeg"));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT([&] { return importError(file); },
                                        "image 0: declares 65535x65535 pixels");
}

// The loader passes an image within the limits on to tinygltf's decoder.
TEST(GltfLimits, SmallImageStillDecodes) {
  const std::string png = smallPng();
  const auto file = writeScratch("small_image.glb", glbWithImage(png, "image/png"));
  auto source = gltf::loadModel(file);
  ASSERT_TRUE(source) << source.error().message;
  ASSERT_EQ(source->model.images.size(), 1u);
  const auto& image = source->model.images[0];
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 2);
  ASSERT_EQ(image.image.size(), 16u);
  EXPECT_EQ(image.image[0], 0xff);  // the first pixel is opaque red
  EXPECT_EQ(image.image[1], 0x00);
  EXPECT_EQ(image.image[3], 0xff);
}

// Within the sides but too many pixels in all (12000 x 12000 = 144 Mpx).
TEST(GltfLimits, ImageOfTooManyPixelsIsRefusedFromItsHeader) {
  const std::string png = pngHeader(12000, 12000);
  const auto file = writeScratch("wide_image.glb", glbWithImage(png, "image/png"));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT([&] { return importError(file); },
                                        "declares 12000x12000 pixels");
}

// A .glb of 2 GiB (a hole: no disk used) is refused by its size, unread.
TEST(GltfLimits, FileOverOneGibIsRefusedUnread) {
  const auto file = limits_test::sparseScratch("huge.glb", std::uintmax_t(2) << 30);
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [&] { return importError(file); },
      "2147483648 bytes; fovea reads at most 1073741824 bytes of glTF");
}

}  // namespace
}  // namespace fovea::scene
