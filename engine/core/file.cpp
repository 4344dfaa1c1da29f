#include "engine/core/file.hpp"

#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace fovea::core {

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

std::filesystem::path atomicTemporaryPath(const std::filesystem::path& path) {
  auto temporary = path;
  temporary += concat(".tmp-", ::getpid());
  return temporary;
}

Result<void> commitAtomicFile(const std::filesystem::path& temporary,
                              const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return fail(path.string(), ": cannot move the finished file into place: ", ec.message());
  }
  return {};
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
