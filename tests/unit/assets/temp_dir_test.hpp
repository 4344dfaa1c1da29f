#pragma once
// A gtest fixture with a temporary folder of its own per test (removed
// after it) and a helper that writes a file there, for the tests that read
// mesh files from disk.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fovea::assets {

class TempDirTest : public ::testing::Test {
 protected:
  explicit TempDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& bytes) {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string prefix_;
  std::filesystem::path dir_;
};

}  // namespace fovea::assets
