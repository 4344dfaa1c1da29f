#include "engine/core/file.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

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

// A writer killed between creating its temporary and renaming it leaves
// "NAME.tmp-PID"; the next write of NAME removes it once that PID is gone,
// and leaves alone those of running processes and of other files.
TEST(File, AtomicWriteRemovesTemporariesOfDeadWriters) {
  const auto path = scratchDir() / "stray.txt";
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  auto strayOf = [&](const std::filesystem::path& target, pid_t pid) {
    auto stray = target;
    stray += ".tmp-" + std::to_string(pid);
    std::ofstream(stray) << "half a fi";
    return stray;
  };
  const auto deadStray = strayOf(path, dead);
  const auto liveStray = strayOf(path, ::getppid());  // the test's parent runs
  const auto otherStray = strayOf(scratchDir() / "other.txt", dead);
  ASSERT_TRUE(writeFileAtomic(path, "whole"));
  EXPECT_FALSE(std::filesystem::exists(deadStray));
  EXPECT_TRUE(std::filesystem::exists(liveStray));
  EXPECT_TRUE(std::filesystem::exists(otherStray));
  EXPECT_EQ(*readTextFile(path), "whole");
  std::filesystem::remove(liveStray);
  std::filesystem::remove(otherStray);
}

TEST(File, ReadWithALimitRefusesALargerFileUnread) {
  const auto path = scratchDir() / "big.bin";
  ASSERT_TRUE(writeFileAtomic(path, std::string(1000, 'x')));
  auto refused = readTextFile(path, 999, "test data", "a reason");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find(
                "big.bin: 1000 bytes; fovea reads at most 999 bytes of test data (a reason)"),
            std::string::npos)
      << refused.error().message;
  auto read = readTextFile(path, 1000, "test data", "a reason");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->size(), 1000u);
}

}  // namespace
}  // namespace fovea::core
