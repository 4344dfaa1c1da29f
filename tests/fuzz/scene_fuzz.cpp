// Scene description JSON (assets/scenes/*.json) through the typed reader and
// every key's checks, then the camera paths a program builds from it,
// sampled over their whole time range.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/scene/scene_description.hpp"
#include "engine/scene/scene_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace fovea;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const scene::ScenePlaceholders placeholders{.buildDir = "/fuzz/build", .sourceDir = "/fuzz/src"};
  auto description = scene::parseSceneDescription(fuzz::asText(data, size),
                                                  "/fuzz/scenes/input.json", placeholders);
  if (!description) {
    FUZZ_CHECK(!description.error().message.empty());
    return 0;
  }
  FUZZ_CHECK(description->display.resolutionPx.x > 0 && description->display.resolutionPx.y > 0);
  for (const scene::SceneGltf& gltf : description->gltf) FUZZ_CHECK(!gltf.file.empty());
  auto paths = scene::makeCameraPaths(*description, "/fuzz/scenes/input.json");
  if (!paths) return 0;
  for (const anim::CameraPath& path : *paths) {
    const double start = path.startSec(), duration = path.durationSec();
    FUZZ_CHECK(std::isfinite(start) && std::isfinite(duration) && duration >= 0.0);
    for (int step = -1; step <= 9; ++step) {
      const anim::CameraPose pose = path.at(start + duration * step / 8.0);
      for (int c = 0; c < 3; ++c) FUZZ_CHECK(std::isfinite(pose.position[c]));
    }
  }
  return 0;
}
