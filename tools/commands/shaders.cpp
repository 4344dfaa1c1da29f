// `fovea shaders`: the shader variants the passes declare.
//   --list                     one line per program variant
//   --emit DIR [--root DIR]    preprocess every stage of every variant into
//                              DIR/<name>__<variant hash>.<vert|frag|comp>, each with a
//                              .sources file beside it (source-string number -> path)
//   --map-log LOG --sources F  print a glslang/driver log with locations mapped back
//                              through an emitted .sources file
// The validation ctest (tests/unit/shaders/validate_shaders.sh) uses all three.
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include "engine/core/file.hpp"
#include "engine/gpu/shader_source.hpp"
#include "engine/passes/shader_catalog.hpp"
#include "tools/cli.hpp"

namespace {

using fovea::core::Result;
namespace gpu = fovea::gpu;
namespace fs = std::filesystem;

constexpr const char* kCommand = "shaders";

// 32-bit FNV-1a of the variant key: short, and the same on every machine and
// run (std::hash is neither), so emitted file names are stable.
std::string shortHash(const std::string& key) {
  std::uint32_t hash = 2166136261u;
  for (unsigned char c : key) hash = (hash ^ c) * 16777619u;
  char text[9];
  std::snprintf(text, sizeof text, "%08x", hash);
  return text;
}

bool isFileNameSafe(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// The stage paths of one program: vertex + fragment, or compute alone.
Result<std::vector<std::string>> stagePaths(const gpu::ShaderProgramDesc& program) {
  const bool graphics = !program.vertexPath.empty() || !program.fragmentPath.empty();
  const bool compute = !program.computePath.empty();
  if (graphics == compute ||
      (graphics && (program.vertexPath.empty() || program.fragmentPath.empty())))
    return fovea::core::fail("program \"", program.name, "\" (", program.variantKey(),
                             "): expected a vertex and a fragment path, or a compute path alone");
  if (compute) return std::vector<std::string>{program.computePath};
  return std::vector<std::string>{program.vertexPath, program.fragmentPath};
}

// The catalogue without repeated variants (same key = same program).
Result<std::vector<gpu::ShaderProgramDesc>> distinctPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  std::set<std::string> keys;
  for (auto& program : fovea::passes::declaredShaderPrograms()) {
    if (!isFileNameSafe(program.name))
      return fovea::core::fail("program name \"", program.name,
                               "\": expected letters, digits, _ and - only (it names files)");
    if (keys.insert(program.name + "\n" + program.variantKey()).second)
      programs.push_back(std::move(program));
  }
  return programs;
}

int list() {
  auto programs = distinctPrograms();
  if (!programs) return fovea::cli::reportError(kCommand, programs.error());
  for (const auto& program : *programs)
    std::printf("%-20s %s  %s\n", program.name.c_str(), shortHash(program.variantKey()).c_str(),
                program.variantKey().c_str());
  std::printf("%zu program variants\n", programs->size());
  return 0;
}

Result<void> writeStage(const fs::path& file, const gpu::PreprocessedShader& shader) {
  if (auto written = fovea::core::writeFileAtomic(file, shader.text); !written) return written;
  std::string sources;
  for (const auto& name : shader.sourceNames) sources += name + "\n";
  fs::path sourcesFile = file;
  sourcesFile += ".sources";
  return fovea::core::writeFileAtomic(sourcesFile, sources);
}

int emit(const fs::path& outDir, const fs::path& root) {
  auto programs = distinctPrograms();
  if (!programs) return fovea::cli::reportError(kCommand, programs.error());
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec)
    return fovea::cli::reportError(
        kCommand, {fovea::core::concat(outDir.string(), ": cannot create folder: ", ec.message())});
  std::map<std::string, std::string> keyOfFile;  // catches hash collisions
  size_t files = 0;
  for (const auto& program : *programs) {
    const std::string key = program.variantKey();
    const std::string context = fovea::core::concat("program \"", program.name, "\" (", key, "): ");
    auto paths = stagePaths(program);
    if (!paths) return fovea::cli::reportError(kCommand, paths.error());
    for (const auto& path : *paths) {
      auto shader = gpu::preprocessShader(root, path, program.defines);
      if (!shader) return fovea::cli::reportError(kCommand, {context + shader.error().message});
      const std::string fileName =
          program.name + "__" + shortHash(key) + "." + gpu::shaderStageName(shader->stage);
      if (auto [it, fresh] = keyOfFile.emplace(fileName, key); !fresh)
        return fovea::cli::reportError(
            kCommand, {context + "file name " + fileName + " is already used by variant " +
                       it->second + "; rename one of the programs"});
      const fs::path file = outDir / fileName;
      if (auto written = writeStage(file, *shader); !written)
        return fovea::cli::reportError(kCommand, written.error());
      std::printf("%s  %s\n", file.string().c_str(), key.c_str());
      ++files;
    }
  }
  std::printf("%zu shader files from %zu program variants in %s\n", files, programs->size(),
              outDir.string().c_str());
  return 0;
}

int mapLog(const fs::path& logFile, const fs::path& sourcesFile) {
  auto log = fovea::core::readTextFile(logFile);
  if (!log) return fovea::cli::reportError(kCommand, log.error());
  auto sources = fovea::core::readTextFile(sourcesFile);
  if (!sources) return fovea::cli::reportError(kCommand, sources.error());
  gpu::PreprocessedShader shader{};
  size_t start = 0;
  while (start < sources->size()) {
    size_t end = sources->find('\n', start);
    if (end == std::string::npos) end = sources->size();
    shader.sourceNames.push_back(sources->substr(start, end - start));
    start = end + 1;
  }
  std::fputs(gpu::mapShaderLog(*log, shader).c_str(), stdout);
  return 0;
}

struct Options {
  bool list = false;
  std::optional<std::string> emitDir, root, logFile, sourcesFile;
};

int runShaders(const Options& o) {
  const int modes = int(o.list) + int(o.emitDir.has_value()) + int(o.logFile.has_value());
  if (modes != 1)
    return fovea::cli::reportError(
        kCommand, {"expected exactly one of --list, --emit DIR, --map-log LOG --sources FILE"});
  if (o.root && !o.emitDir)
    return fovea::cli::reportError(kCommand, {"--root applies to --emit only"});
  if (o.sourcesFile && !o.logFile)
    return fovea::cli::reportError(kCommand, {"--sources applies to --map-log only"});
  if (o.list) return list();
  if (o.emitDir) return emit(*o.emitDir, o.root ? fs::path(*o.root) : gpu::shaderRoot());
  if (!o.sourcesFile)
    return fovea::cli::reportError(kCommand, {"--map-log expects --sources FILE.sources too"});
  return mapLog(*o.logFile, *o.sourcesFile);
}

fovea::cli::Run declareShaders(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_flag("--list", o->list, "one line per program variant");
  app.add_option("--emit", o->emitDir, "preprocess every stage of every variant into DIR")
      ->type_name("DIR");
  app.add_option("--root", o->root, "with --emit: the shader sources (default: the engine's)")
      ->type_name("DIR");
  app.add_option("--map-log", o->logFile,
                 "print a glslang/driver log with its locations mapped back to the sources")
      ->type_name("LOG");
  app.add_option("--sources", o->sourcesFile, "with --map-log: the emitted stage's .sources file")
      ->type_name("FILE.sources");
  return [o](const std::string&) { return runShaders(*o); };
}

const fovea::cli::Registration registration{
    kCommand, "list or emit every declared shader variant (--list, --emit DIR)", declareShaders};

}  // namespace
