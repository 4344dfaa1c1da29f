#include "engine/core/file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <iterator>

namespace fovea::core {
namespace {

constexpr std::string_view kTemporaryInfix = ".tmp-";

// fsync of a file or folder by name; folders are opened read-only, as
// POSIX allows for fsync.
Result<void> syncPath(const std::filesystem::path& path, bool folder) {
  const int fd = ::open(path.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_WRONLY) | O_CLOEXEC);
  if (fd < 0) return fail(path.string(), ": cannot open to sync: ", std::strerror(errno));
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (synced != 0) return fail(path.string(), ": fsync failed: ", std::strerror(error));
  return {};
}

std::filesystem::path folderOf(const std::filesystem::path& path) {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

// Temporaries of `path` left by writers that were killed before they
// renamed theirs ("name.tmp-PID" whose PID no longer runs). A PID that was
// reused keeps its stray file until a later write; nothing else is removed.
void removeStrayTemporaries(const std::filesystem::path& path) {
  const std::string prefix = path.filename().string() + std::string(kTemporaryInfix);
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folderOf(path), ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string_view digits = std::string_view(name).substr(prefix.size());
    pid_t pid = 0;
    const auto [end, parsed] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (parsed != std::errc{} || end != digits.data() + digits.size() || pid <= 0) continue;
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace

Result<std::string> readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return fail(path.string(), ": file not found");
  if (std::filesystem::is_directory(path, ec))
    return fail(path.string(), ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path.string(), ": cannot open for reading: ", std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return fail(path.string(), ": read error");
  return text;
}

Result<std::string> readTextFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                                 std::string_view what, std::string_view why) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > maxBytes)
    return fail(path.string(), ": ", size, " bytes; fovea reads at most ", maxBytes, " bytes of ",
                what, " (", why, ")");
  auto text = readTextFile(path);
  // A file that grew between the size check and the read (or a pipe, whose
  // size is unknown) is still held to the limit.
  if (text && text->size() > maxBytes)
    return fail(path.string(), ": more than ", maxBytes, " bytes; fovea reads at most ", maxBytes,
                " bytes of ", what, " (", why, ")");
  return text;
}

std::filesystem::path atomicTemporaryPath(const std::filesystem::path& path) {
  auto temporary = path;
  temporary += concat(kTemporaryInfix, ::getpid());
  return temporary;
}

Result<void> commitAtomicFile(const std::filesystem::path& temporary,
                              const std::filesystem::path& path) {
  std::error_code ec;
  // The data reaches the disk before the name does: otherwise a crash just
  // after the rename could leave the new name over an empty file.
  if (auto synced = syncPath(temporary, false); !synced) {
    std::filesystem::remove(temporary, ec);
    return synced;
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return fail(path.string(), ": cannot move the finished file into place: ", ec.message());
  }
  removeStrayTemporaries(path);
  // The rename itself is durable once the folder is synced.
  return syncPath(folderOf(path), true);
}

Result<void> writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
  const auto temporary = atomicTemporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return fail(path.string(), ": cannot open for writing: ", std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(temporary, ec);
      return fail(path.string(), ": write failed (disk full?)");
    }
  }
  return commitAtomicFile(temporary, path);
}

}  // namespace fovea::core
