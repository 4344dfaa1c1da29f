#pragma once
// What one `fovea bench` run is asked for; tools/commands/bench.cpp fills it
// from the command line (docs/bench.md).
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/passes/gd_ssao.hpp"
#include "tools/bench/bench_gazes.hpp"

namespace fovea::tools::bench {

namespace fs = std::filesystem;

// The estimators `fovea bench` runs unless --estimators says otherwise.
inline const std::vector<passes::AoEstimator> kAllEstimators{passes::AoEstimator::hemisphere,
                                                             passes::AoEstimator::gtao};

struct Options {
  std::vector<fs::path> scenes;
  std::vector<std::size_t> cameras;  // empty: all
  std::vector<glm::ivec2> resolutions{{1280, 720}};
  std::vector<GazeChoice> gazes;
  // The AO estimators whose methods are run (--estimators), in this order.
  std::vector<passes::AoEstimator> estimators = kAllEstimators;
  int frames = 5, warmup = 1, rays = 256;
  fs::path out = "out/bench";
  fs::path buildDir;
  bool plots = true;
  // Only the methods' times (bench_timing.hpp): no references, metrics,
  // JND or images.
  bool timingOnly = false;
  std::string command;
};

}  // namespace fovea::tools::bench
