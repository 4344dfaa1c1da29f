// The GLSL preprocessor (#version, #include, #line, comments, defines) over
// files held in memory, and the log mapping that turns a driver's "N:LINE"
// back into file names.
//
// Input: sections, each starting with a line "--- NAME"; the text before the
// first one is "main.frag", the shader preprocessed. A section named
// "defines" holds NAME or NAME=VALUE lines; one named "log" is a driver log to
// map; any other NAME is a file ("include/x.glsl").
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/gpu/shader_source.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace fovea;

namespace {

struct Sections {
  gpu::InMemoryShaderFiles files;
  std::vector<gpu::ShaderDefine> defines;
  std::string log;
};

// Removes and returns the first line of `text`; `hadNewline` says whether a
// '\n' ended it.
std::string_view takeLine(std::string_view& text, bool& hadNewline) {
  const std::size_t end = text.find('\n');
  hadNewline = end != std::string_view::npos;
  const std::string_view line = text.substr(0, end);
  text.remove_prefix(hadNewline ? end + 1 : text.size());
  return line;
}

void addSection(Sections& sections, const std::string& name, const std::string& text) {
  if (name == "log") {
    sections.log = text;
  } else if (name == "defines") {
    std::string_view rest = text;
    bool hadNewline = false;
    while (!rest.empty()) {
      const std::string_view line = takeLine(rest, hadNewline);
      const std::size_t equals = line.find('=');
      sections.defines.push_back(
          {.name = std::string(line.substr(0, equals)),
           .value = equals == std::string_view::npos ? "" : std::string(line.substr(equals + 1))});
    }
  } else {
    sections.files.add(name, text);
  }
}

Sections split(std::string_view input) {
  Sections sections;
  std::string name = "main.frag";
  std::string text;
  bool hadNewline = false;
  while (!input.empty()) {
    const std::string_view line = takeLine(input, hadNewline);
    if (line.starts_with("--- ")) {
      addSection(sections, name, text);
      name = std::string(line.substr(4));
      text.clear();
    } else {
      text += line;
      if (hadNewline) text += '\n';
    }
  }
  addSection(sections, name, text);
  return sections;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Sections sections = split(fuzz::asText(data, size));
  auto shader = gpu::preprocessShader(sections.files, "main.frag", sections.defines);
  if (!shader) {
    FUZZ_CHECK(!shader.error().message.empty());
    return 0;
  }
  FUZZ_CHECK(shader->stage == gpu::ShaderStage::fragment);
  FUZZ_CHECK(!shader->sourceNames.empty() && shader->sourceNames.front() == "main.frag");
  FUZZ_CHECK(shader->text.starts_with("#version 450"));
  for (const std::string& name : shader->sourceNames) FUZZ_CHECK(sections.files.isFile(name));
  (void)gpu::mapShaderLog(sections.log, *shader);
  return 0;
}
