#pragma once
// A scratch folder per test binary run, and writing a test's small input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fovea::limits_test {

inline std::filesystem::path scratchFile(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("fovea_limits_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline std::filesystem::path writeScratch(const std::string& name, const std::string& bytes) {
  const auto path = scratchFile(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// A file that claims `bytes` without using the disk (a hole).
inline std::filesystem::path sparseScratch(const std::string& name, std::uintmax_t bytes) {
  const auto path = writeScratch(name, "");
  std::filesystem::resize_file(path, bytes);
  return path;
}

}  // namespace fovea::limits_test
