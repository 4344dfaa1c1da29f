#pragma once
// Runs a shell command for the window tests: its stdout and stderr
// together, and its wait status.
#include <array>
#include <cstdio>
#include <string>

namespace fovea::test {

inline std::string runCommand(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return "popen failed";
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  status = pclose(pipe);
  return output;
}

}  // namespace fovea::test
