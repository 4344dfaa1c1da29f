#include "engine/core/file.hpp"

#include <gtest/gtest.h>

namespace fovea::core {
namespace {

std::filesystem::path scratchDir() {
  auto dir =
      std::filesystem::temp_directory_path() /
      ("fovea_core_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(File, AtomicWriteThenReadRoundTrips) {
  auto path = scratchDir() / "a.txt";
  ASSERT_TRUE(writeFileAtomic(path, "hello\nworld"));
  auto text = readTextFile(path);
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_EQ(*text, "hello\nworld");
  EXPECT_FALSE(std::filesystem::exists(atomicTemporaryPath(path)));
}

TEST(File, MissingFileNamesThePath) {
  auto text = readTextFile("/nonexistent/fovea/x.glsl");
  ASSERT_FALSE(text);
  EXPECT_NE(text.error().message.find("/nonexistent/fovea/x.glsl"), std::string::npos);
  EXPECT_NE(text.error().message.find("not found"), std::string::npos);
}

TEST(File, WriteIntoMissingDirectoryFailsCleanly) {
  auto result = writeFileAtomic("/nonexistent/fovea/out.png", "x");
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("/nonexistent/fovea/out.png"), std::string::npos);
}

TEST(File, DirectoryIsNotAFile) {
  auto text = readTextFile(scratchDir());
  ASSERT_FALSE(text);
  EXPECT_NE(text.error().message.find("directory"), std::string::npos);
}

}  // namespace
}  // namespace fovea::core
