#pragma once
// Reading and writing whole files. Writes are atomic and durable: the bytes
// go to a temporary file beside the target, are flushed to the disk (fsync),
// and the temporary is renamed over the target, whose folder is then synced
// too. A reader, or the next run after a crash or kill -9, sees the previous
// whole file or the new whole file, never a part of one.
//
// A kill -9 between opening the temporary and renaming it leaves the
// temporary behind ("name.tmp-PID"); the next write of the same file removes
// those whose process is gone.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/core/result.hpp"

namespace fovea::core {

Result<std::string> readTextFile(const std::filesystem::path& path);
// As readTextFile, but a file larger than maxBytes is refused before it is
// read: "F: 3000000000 bytes; fovea reads at most 1073741824 bytes of
// <what> (why)". `what` and `why` name the kind of file and the limit's reason.
Result<std::string> readTextFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                                 std::string_view what, std::string_view why);

Result<void> writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);
// The temporary name writeFileAtomic uses; for writers (e.g. image encoders)
// that must write through their own library and then call commitAtomicFile,
// which syncs the temporary, renames it over `path` and syncs the folder.
std::filesystem::path atomicTemporaryPath(const std::filesystem::path& path);
Result<void> commitAtomicFile(const std::filesystem::path& temporary,
                              const std::filesystem::path& path);

}  // namespace fovea::core
