#include "tools/bench/scene_options.hpp"

#include <limits>

#include "tools/cli_options.hpp"

namespace fovea::tools {

void addCameraOptions(CLI::App& app, CameraChoice& choice) {
  cli::addWholeNumber(app, "--camera", choice.index, 0, std::numeric_limits<long long>::max(),
                      "the scene's camera N (default: its active camera, else camera 0)");
  app.add_option("--eye", choice.eye, "a camera at this point instead (with --look-at)")
      ->type_name("X,Y,Z");
  app.add_option("--look-at", choice.lookAt, "the point the --eye camera looks at")
      ->type_name("X,Y,Z");
  cli::addPositiveNumber(app, "--fov", choice.fovDeg, 179.0,
                         "vertical field of view in degrees (default: the camera's)", "DEG");
}

void addBuildDirOption(CLI::App& app, std::filesystem::path& dir) {
  dir = defaultBuildDir();
  app.add_option("--build-dir", dir, "the build tree whose assets/ the scene files refer to")
      ->type_name("DIR");
}

}  // namespace fovea::tools
