// mapShaderLog: rewrites the source-string numbers that drivers print into
// the file names the preprocessor recorded, so a compile error reads
// "shaders/include/x.glsl:12" instead of "1:12".
#include <regex>
#include <vector>

#include "engine/gpu/shader_source.hpp"

namespace fovea::gpu {
namespace {

// The three location styles seen in practice. Each regex captures
// (prefix, source number, line, rest); the prefix keeps glslang's severity.
const std::vector<std::regex>& logStyles() {
  static const std::vector<std::regex> styles = {
      // glslang: "ERROR: 0:12: 'x' : undeclared identifier"
      std::regex(R"(^(\s*(?:ERROR|WARNING|NOTE|INTERNAL ERROR|UNIMPLEMENTED): )(\d+):(\d+)(:.*)$)"),
      // Mesa: "0:12(5): error: `x' undeclared"
      std::regex(R"(^(\s*)(\d+):(\d+)(\(\d+\):.*)$)"),
      // NVIDIA: "0(12) : error C1008: undefined variable "x""
      std::regex(R"(^(\s*)(\d+)\((\d+)\)(\s*:.*)$)"),
  };
  return styles;
}

std::string mapLine(const std::string& line, const PreprocessedShader& shader) {
  for (const auto& style : logStyles()) {
    std::smatch match;
    if (!std::regex_match(line, match, style)) continue;
    // The line number carries the file (see shaderLinesPerSource); the
    // printed source number is not trusted. Numbers we did not hand out stay.
    const std::string number = match[3].str();
    if (number.size() > 9) return line;
    const long reported = std::stol(number);
    const auto source = static_cast<size_t>(reported / shaderLinesPerSource);
    if (source >= shader.sourceNames.size()) return line;
    return match[1].str() + "shaders/" + shader.sourceNames[source] + ":" +
           std::to_string(reported % shaderLinesPerSource) + match[4].str();
  }
  return line;
}

}  // namespace

std::string mapShaderLog(std::string_view driverLog, const PreprocessedShader& shader) {
  std::string mapped;
  size_t start = 0;
  while (start < driverLog.size()) {
    size_t end = driverLog.find('\n', start);
    const bool hasNewline = end != std::string_view::npos;
    if (!hasNewline) end = driverLog.size();
    mapped += mapLine(std::string(driverLog.substr(start, end - start)), shader);
    if (hasNewline) mapped += '\n';
    start = end + 1;
  }
  return mapped;
}

}  // namespace fovea::gpu
