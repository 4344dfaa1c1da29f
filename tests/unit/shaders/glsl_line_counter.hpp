#pragma once
// An independent reading of GLSL 4.50 §3.4 for the tests: lines are counted
// from 1 in source string 0; after a `#line L N` directive the next line is
// line L of source string N. Used to check where a preprocessed line came
// from without trusting the preprocessor's own bookkeeping. fovea numbers
// source N's lines from N * 100000 (so the line alone names the file, see
// shaderLinesPerSource); the line within the file is what remains.
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fovea::gpu::testing {

struct LineOrigin {
  std::string file;
  int line = 0;
};

// Where the first output line containing `needle` came from, or nullopt.
inline std::optional<LineOrigin> originOfLineContaining(const std::string& text,
                                                        const std::vector<std::string>& names,
                                                        const std::string& needle) {
  std::istringstream lines(text);
  std::string line;
  int lineNumber = 1;
  size_t sourceNumber = 0;
  while (std::getline(lines, line)) {
    if (line.find(needle) != std::string::npos) {
      if (sourceNumber >= names.size()) return std::nullopt;
      return LineOrigin{names[sourceNumber], lineNumber - static_cast<int>(sourceNumber) * 100000};
    }
    if (line.rfind("#line ", 0) == 0) {
      std::istringstream directive(line.substr(6));
      directive >> lineNumber >> sourceNumber;
      continue;
    }
    ++lineNumber;
  }
  return std::nullopt;
}

}  // namespace fovea::gpu::testing
