#include "engine/image/image_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace fovea::image {
namespace {

std::filesystem::path scratch(const std::string& name) {
  auto dir =
      std::filesystem::temp_directory_path() / ("fovea_image_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(ImageFile, PngRoundTripIsExactAndLeavesNoTemporary) {
  Image8 image{3, 2, 4, {}};
  for (int i = 0; i < 24; ++i) image.pixels.push_back(static_cast<std::uint8_t>(i * 10));
  const auto path = scratch("a.png");
  ASSERT_TRUE(writeImage(path, image));
  auto back = readImage8(path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->width, 3);
  EXPECT_EQ(back->height, 2);
  EXPECT_EQ(back->channels, 4);
  EXPECT_EQ(back->pixels, image.pixels);
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST(ImageFile, ExrKeepsFloats) {
  ImageFloat image{2, 1, 1, {0.125f, 3.5f}};
  const auto path = scratch("ao.exr");
  ASSERT_TRUE(writeImage(path, image));
  auto back = readImageFloat(path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_THAT(back->pixels, ::testing::ElementsAre(0.125f, 3.5f));
}

TEST(ImageFile, BadShapesAndPlacesAreClearErrors) {
  auto wrongCount = writeImage(scratch("b.png"), Image8{2, 2, 3, std::vector<std::uint8_t>(5)});
  ASSERT_FALSE(wrongCount);
  EXPECT_THAT(wrongCount.error().message, ::testing::HasSubstr("5 values given for a 2x2x3 image"));
  auto noDir = writeImage("/nonexistent/dir/c.png", Image8{1, 1, 1, {0}});
  ASSERT_FALSE(noDir);
  EXPECT_THAT(noDir.error().message, ::testing::HasSubstr("/nonexistent/dir/c.png"));
  auto badExtension = writeImage(scratch("d.notanimage"), Image8{1, 1, 1, {0}});
  ASSERT_FALSE(badExtension);
  EXPECT_THAT(badExtension.error().message, ::testing::HasSubstr("no image writer"));
}

TEST(ImageFile, UndecodableFileIsAnErrorNamingIt) {
  const auto path = scratch("garbage.png");
  std::ofstream(path) << "this is not a png";
  auto image = readImage8(path);
  ASSERT_FALSE(image);
  EXPECT_THAT(image.error().message, ::testing::HasSubstr("garbage.png"));
}

}  // namespace
}  // namespace fovea::image
