// dataDir() of an installed fovea. The engine is a static library, so its
// code runs inside the host's executable and "beside the library" can only
// mean beside that executable: a program installed into fovea's prefix
// (<prefix>/bin) finds <prefix>/share/fovea. Hosts that live elsewhere set
// $FOVEA_SHADER_DIR or pass the folder to gpu::ShaderLibrary; their CMake
// gets it from find_package(fovea) as fovea_SHADER_DIR (docs/install.md).
#include <system_error>

#include "engine/core/data_dir.hpp"

namespace fovea::core {

std::filesystem::path dataDir() {
  // FOVEA_DATA_DIR_FROM_BIN: share/fovea as seen from bin/ ("../share/fovea"),
  // from the install layout; no absolute path.
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  // Without /proc the folder is unknown; this path then names the cause in
  // the "file not found" error of the first shader read.
  if (error) return std::filesystem::path("<fovea data dir unknown: /proc/self/exe unreadable>");
  return (executable.parent_path() / FOVEA_DATA_DIR_FROM_BIN).lexically_normal();
}

}  // namespace fovea::core
