// Each broken file in data/broken gives its own error naming the file and
// the element, and leaves the World and the assets untouched.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/ecs/world.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/scene_assets.hpp"

namespace fovea::scene {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string brokenDir = FOVEA_SOURCE_DIR "/tests/unit/scene/data/broken/";

struct BrokenCase {
  std::string file;
  std::vector<std::string> mentions;  // parts the message must contain
};

class GltfBroken : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(GltfBroken, GivesItsErrorAndChangesNothing) {
  const BrokenCase& c = GetParam();
  ecs::World world;
  SceneAssets assets;
  auto result = importGltf(brokenDir + c.file, world, assets);
  ASSERT_FALSE(result.has_value()) << c.file << " loaded";
  const std::string& message = result.error().message;
  EXPECT_THAT(message, HasSubstr(c.file));
  for (const std::string& part : c.mentions) EXPECT_THAT(message, HasSubstr(part));
  EXPECT_EQ(world.aliveCount(), 0u);
  EXPECT_TRUE(assets.meshes.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Files, GltfBroken,
    ::testing::Values(
        BrokenCase{"accessor_past_buffer_view.gltf",
                   {"mesh 0 (\"tri\") primitive 0 POSITION", "accessor 0",
                    "reach past the end of bufferView 0", "36 bytes"}},
        BrokenCase{"buffer_view_past_buffer.gltf", {"bufferView 0", "past the end of buffer 0"}},
        BrokenCase{"index_past_vertex_count.gltf",
                   {"mesh 0 (\"tri\") primitive 0", "index 2 is 7", "vertex count 3"}},
        BrokenCase{"nan_position.gltf", {"POSITION", "element 1 component 1", "nan", "finite"}},
        BrokenCase{"infinite_position.gltf", {"POSITION", "element 2 component 1", "inf"}},
        BrokenCase{"float_indices.gltf", {"indices", "componentType 5126", "unsigned"}},
        BrokenCase{"stride_too_small.gltf", {"byteStride 8", "smaller than one element (12"}},
        BrokenCase{"sparse_index_past_count.gltf",
                   {"accessor 0", "sparse index 0 is 9", "count 3"}},
        BrokenCase{"node_cycle.gltf", {"node", "reached twice"}},
        BrokenCase{"image_does_not_decode.gltf", {"image"}},
        BrokenCase{"missing_buffer_file.gltf", {"missing.bin"}}, BrokenCase{"truncated.gltf", {}},
        BrokenCase{"wrong_length.glb", {"header says the file is 732 bytes", "632 bytes"}},
        BrokenCase{"truncated.glb", {"header says the file is 632 bytes", "622 bytes"}},
        BrokenCase{"does_not_exist.gltf", {"not found"}}),
    [](const ::testing::TestParamInfo<BrokenCase>& param) {
      std::string name = param.param.file;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

TEST(GltfBrokenMessages, EveryBrokenFileFailsAndTheMessagesArePrinted) {
  // Also catches a broken file added to data/broken without a case above.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(brokenDir)) {
    ecs::World world;
    SceneAssets assets;
    auto result = importGltf(entry.path(), world, assets);
    ASSERT_FALSE(result.has_value()) << entry.path();
    std::printf("%s\n", result.error().message.c_str());
    ++files;
  }
  EXPECT_EQ(files, 14);
}

}  // namespace
}  // namespace fovea::scene
