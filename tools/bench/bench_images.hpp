#pragma once
// The bench's pictures (docs/bench.md "Output"): AO and sample-count maps as
// 8-bit gray PNGs, and JND maps scaled so that their threshold shows.
#include <filesystem>
#include <span>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::tools::bench {

// Values in [0, 1], top row first, as an 8-bit gray PNG.
core::Result<void> writeGray(const std::filesystem::path& file, std::span<const float> values,
                             glm::ivec2 size);

// A JND map (reference/jnd.hpp), top row first: linear, 0 black and
// `whiteJnd` or more white. With the default 2, threshold (1 JND) is mid-gray.
core::Result<void> writeJndMap(const std::filesystem::path& file, std::span<const float> jnd,
                               glm::ivec2 size, float whiteJnd = 2.0f);

}  // namespace fovea::tools::bench
