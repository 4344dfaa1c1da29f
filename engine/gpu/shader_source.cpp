#include "engine/gpu/shader_source.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cstdlib>
#include <optional>
#include <set>

#include "engine/core/data_dir.hpp"
#include "engine/core/file.hpp"

namespace fovea::gpu {
namespace fs = std::filesystem;

namespace {

std::optional<ShaderStage> stageForExtension(std::string_view path) {
  if (path.ends_with(".vert")) return ShaderStage::vertex;
  if (path.ends_with(".frag")) return ShaderStage::fragment;
  if (path.ends_with(".comp")) return ShaderStage::compute;
  return std::nullopt;
}

// The file split into lines without their terminators ("\n" or "\r\n"); a
// final line without a newline still counts, an empty tail after one does not.
std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

// The code on one line with `//` and `/* */` comments blanked out. `inBlock`
// carries an open block comment from line to line, so that a directive inside
// a comment is never acted on.
std::string codeOf(const std::string& line, bool& inBlock) {
  std::string code;
  for (size_t i = 0; i < line.size(); ++i) {
    if (inBlock) {
      if (line.compare(i, 2, "*/") == 0) {
        inBlock = false;
        ++i;
        code += ' ';
      }
    } else if (line.compare(i, 2, "/*") == 0) {
      inBlock = true;
      ++i;
    } else if (line.compare(i, 2, "//") == 0) {
      break;
    } else {
      code += line[i];
    }
  }
  return code;
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  return text;
}

// "#  include "x"" -> {"include", "\"x\""}; not a directive -> nullopt.
struct Directive {
  std::string name;
  std::string rest;
};
std::optional<Directive> directiveOf(std::string_view code) {
  code = trimmed(code);
  if (!code.starts_with('#')) return std::nullopt;
  code = trimmed(code.substr(1));
  size_t nameEnd = 0;
  while (nameEnd < code.size() && std::isalpha(static_cast<unsigned char>(code[nameEnd])))
    ++nameEnd;
  return Directive{std::string(code.substr(0, nameEnd)),
                   std::string(trimmed(code.substr(nameEnd)))};
}

bool isIdentifier(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// `path` lexically normal in '/' form, or nullopt when it leaves the root
// (absolute, empty, or starting with "..").
std::optional<std::string> insideRoot(const fs::path& path) {
  const fs::path normal = path.lexically_normal();
  if (normal.empty() || normal.is_absolute() || *normal.begin() == ".." || normal == ".")
    return std::nullopt;
  return normal.generic_string();
}

// Expands includes into one text with `#line` directives. Every file gets a
// source-string number on first inclusion; `stack` is the chain of files
// being expanded (cycle detection), `included` every file seen so far
// (include-once).
class Expander {
 public:
  explicit Expander(const ShaderFiles& files) : files_(files) {}

  // Appends `lines` of file `name` from index `first`, expanding includes.
  core::Result<void> expand(const std::string& name, const std::vector<std::string>& lines,
                            size_t first, bool& inBlock) {
    const int number = sourceNumberOf(name);
    if (lines.size() >= static_cast<size_t>(shaderLinesPerSource))
      return core::fail(name, ": has ", lines.size(), " lines; expected fewer than ",
                        shaderLinesPerSource, " (the #line numbering gives each file that range)");
    stack_.push_back(name);
    for (size_t index = first; index < lines.size(); ++index) {
      const int lineNumber = static_cast<int>(index) + 1;
      const std::string code = codeOf(lines[index], inBlock);
      auto directive = directiveOf(code);
      if (directive && directive->name == "version")
        return core::fail(name, ":", lineNumber,
                          ": found a second #version; expected it only once, at the top of the "
                          "top-level shader");
      if (!directive || directive->name != "include") {
        text_ += lines[index];
        text_ += '\n';
        continue;
      }
      auto done = include(name, lineNumber, number, directive->rest);
      if (!done) return std::unexpected(done.error());
    }
    if (inBlock)
      return core::fail(name, ":", lines.size(),
                        ": found the end of the file inside a /* comment; expected */");
    stack_.pop_back();
    return {};
  }

  void append(std::string_view text) { text_ += text; }
  std::string takeText() { return std::move(text_); }
  std::vector<std::string> takeNames() { return std::move(names_); }
  void addName(const std::string& name) { names_.push_back(name); }

 private:
  int sourceNumberOf(const std::string& name) const {
    auto it = std::find(names_.begin(), names_.end(), name);
    assert(it != names_.end());
    return static_cast<int>(it - names_.begin());
  }

  core::Result<void> include(const std::string& from, int lineNumber, int fromNumber,
                             const std::string& argument) {
    const std::string where = core::concat(from, ":", lineNumber, ": ");
    if (argument.size() < 3 || argument.front() != '"' || argument.back() != '"' ||
        std::count(argument.begin(), argument.end(), '"') != 2)
      return core::fail(where, "expected #include \"name.glsl\", found #include ", argument);
    const std::string target = argument.substr(1, argument.size() - 2);

    // The including file's folder first, then the shared include/ folder.
    const std::vector<std::string> candidates = {
        (fs::path(from).parent_path() / target).lexically_normal().generic_string(),
        (fs::path("include") / target).lexically_normal().generic_string()};
    std::optional<std::string> found;
    for (const auto& candidate : candidates)
      if (files_.isFile(candidate)) {
        found = candidate;
        break;
      }
    if (!found)
      return core::fail(where, "cannot find include \"", target, "\" (searched ",
                        files_.shown(candidates[0]), ", ", files_.shown(candidates[1]), ")");
    auto name = insideRoot(*found);
    if (!name)
      return core::fail(where, "include \"", target, "\" resolves to ", files_.shown(*found),
                        ", expected a file inside the shader root ", files_.rootShown());

    if (std::find(stack_.begin(), stack_.end(), *name) != stack_.end()) {
      std::string chain;
      for (const auto& link : stack_) chain += link + " -> ";
      return core::fail(where, "include cycle: ", chain, *name);
    }
    if (std::find(names_.begin(), names_.end(), *name) != names_.end()) {
      // Already part of this shader: a comment keeps the line count intact.
      text_ += "// already included: " + *name + "\n";
      return {};
    }

    auto source = files_.read(*name);
    if (!source) return core::prefixed(source.error(), where);
    names_.push_back(*name);
    const int number = static_cast<int>(names_.size() - 1);
    text_ += core::concat("#line ", number * shaderLinesPerSource + 1, " ", number, "\n");
    bool inBlock = false;
    auto expanded = expand(*name, splitLines(*source), 0, inBlock);
    if (!expanded) return expanded;
    // Back in the including file, on the line after the #include.
    text_ += core::concat("#line ", fromNumber * shaderLinesPerSource + lineNumber + 1, " ",
                          fromNumber, "\n");
    return {};
  }

  const ShaderFiles& files_;
  std::string text_;
  std::vector<std::string> names_;
  std::vector<std::string> stack_;
};

// Index of the `#version 450 [core]` line: only blank lines and comments may
// come before it.
core::Result<size_t> findVersionLine(const std::string& name, const std::vector<std::string>& lines,
                                     bool& inBlock, bool& isCore) {
  const char* expected = "expected \"#version 450\" or \"#version 450 core\" before any code";
  for (size_t index = 0; index < lines.size(); ++index) {
    const std::string code = codeOf(lines[index], inBlock);
    if (trimmed(code).empty()) continue;
    auto directive = directiveOf(code);
    if (directive && directive->name == "version" &&
        (directive->rest == "450" || directive->rest.starts_with("450 "))) {
      const std::string_view profile = trimmed(std::string_view(directive->rest).substr(3));
      if (profile.empty() || profile == "core") {
        isCore = profile == "core";
        return index;
      }
    }
    return core::fail(name, ":", index + 1, ": ", expected, ", found \"", trimmed(lines[index]),
                      "\"");
  }
  return core::fail(name, ":", lines.size(), ": ", expected, ", found the end of the file");
}

core::Result<std::vector<ShaderDefine>> checkedSortedDefines(const std::string& name,
                                                             std::vector<ShaderDefine> defines) {
  std::stable_sort(defines.begin(), defines.end(),
                   [](const ShaderDefine& a, const ShaderDefine& b) { return a.name < b.name; });
  for (size_t i = 0; i < defines.size(); ++i) {
    if (!isIdentifier(defines[i].name))
      return core::fail(name, ": define \"", defines[i].name,
                        "\" is not a GLSL identifier; expected letters, digits and _");
    if (defines[i].value.find('\n') != std::string::npos)
      return core::fail(name, ": define ", defines[i].name,
                        " has a newline in its value; expected one line");
    if (i > 0 && defines[i].name == defines[i - 1].name)
      return core::fail(name, ": define ", defines[i].name,
                        " is given twice in one variant; expected each name once");
  }
  return defines;
}

}  // namespace

ShaderProgramDesc fullscreenProgram(std::string name, std::string fragmentPath,
                                    std::vector<ShaderDefine> defines) {
  return {.name = std::move(name),
          .vertexPath = "fullscreen.vert",
          .fragmentPath = std::move(fragmentPath),
          .defines = std::move(defines)};
}

std::string ShaderProgramDesc::variantKey() const {
  std::string key;
  for (const std::string* path : {&vertexPath, &fragmentPath, &computePath})
    if (!path->empty()) key += (key.empty() ? "" : "+") + *path;
  auto sorted = defines;
  std::sort(sorted.begin(), sorted.end(), [](const ShaderDefine& a, const ShaderDefine& b) {
    return a.name != b.name ? a.name < b.name : a.value < b.value;
  });
  for (const auto& define : sorted)
    key += "|" + define.name + (define.value.empty() ? "" : "=" + define.value);
  return key;
}

ShaderStage shaderStageFromPath(std::string_view path) {
  auto stage = stageForExtension(path);
  assert(stage && "shader paths end in .vert, .frag or .comp (preprocessShader checks)");
  return stage.value_or(ShaderStage::fragment);
}

const char* shaderStageName(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::vertex: return "vert";
    case ShaderStage::fragment: return "frag";
    case ShaderStage::compute: return "comp";
  }
  return "unknown";
}

std::filesystem::path shaderRoot() {
  if (const char* dir = std::getenv("FOVEA_SHADER_DIR"); dir && *dir) return dir;
  return core::dataDir() / "shaders";
}

bool ShaderDirectory::isFile(const std::string& name) const {
  std::error_code ec;
  return fs::is_regular_file(root_ / name, ec);
}

core::Result<std::string> ShaderDirectory::read(const std::string& name) const {
  return core::readTextFile(root_ / name);
}

std::string ShaderDirectory::shown(const std::string& name) const {
  return (root_ / name).lexically_normal().string();
}

core::Result<std::string> InMemoryShaderFiles::read(const std::string& name) const {
  auto it = files_.find(name);
  if (it == files_.end()) return core::fail(name, ": not found among the shader files in memory");
  return it->second;
}

core::Result<PreprocessedShader> preprocessShader(const std::filesystem::path& root,
                                                  const std::string& relativePath,
                                                  const std::vector<ShaderDefine>& defines) {
  return preprocessShader(ShaderDirectory(root), relativePath, defines);
}

core::Result<PreprocessedShader> preprocessShader(const ShaderFiles& files,
                                                  const std::string& relativePath,
                                                  const std::vector<ShaderDefine>& defines) {
  auto stage = stageForExtension(relativePath);
  if (!stage)
    return core::fail(relativePath, ": unknown shader stage; expected a name ending in .vert, ",
                      ".frag or .comp");
  auto name = insideRoot(relativePath);
  if (!name)
    return core::fail(relativePath, ": expected a path relative to the shader root ",
                      files.rootShown());
  auto source = files.read(*name);
  if (!source) return std::unexpected(source.error());
  auto sortedDefines = checkedSortedDefines(*name, defines);
  if (!sortedDefines) return std::unexpected(sortedDefines.error());

  const std::vector<std::string> lines = splitLines(*source);
  bool inBlock = false;
  bool isCore = false;
  auto versionIndex = findVersionLine(*name, lines, inBlock, isCore);
  if (!versionIndex) return std::unexpected(versionIndex.error());

  // #version first (dropping any comments before it), then the defines, then
  // a #line that puts the driver back on the line after #version.
  Expander expander(files);
  expander.addName(*name);
  expander.append(isCore ? "#version 450 core\n" : "#version 450\n");
  for (const auto& define : *sortedDefines)
    expander.append("#define " + define.name + (define.value.empty() ? "" : " " + define.value) +
                    "\n");
  expander.append(core::concat("#line ", *versionIndex + 2, " 0\n"));
  auto expanded = expander.expand(*name, lines, *versionIndex + 1, inBlock);
  if (!expanded) return std::unexpected(expanded.error());
  return PreprocessedShader{*stage, *name, expander.takeText(), expander.takeNames()};
}

}  // namespace fovea::gpu
