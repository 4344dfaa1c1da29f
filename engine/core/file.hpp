#pragma once
// Reading and writing whole files. Writes are atomic: the bytes go to a
// temporary file beside the target which is renamed over it, so a reader
// never sees half a screenshot, recording or report.
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/core/result.hpp"

namespace fovea::core {

Result<std::string> readTextFile(const std::filesystem::path& path);
Result<void> writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);
// The temporary name writeFileAtomic uses; for writers (e.g. image encoders)
// that must write through their own library and then call commitAtomicFile.
std::filesystem::path atomicTemporaryPath(const std::filesystem::path& path);
Result<void> commitAtomicFile(const std::filesystem::path& temporary,
                              const std::filesystem::path& path);

}  // namespace fovea::core
