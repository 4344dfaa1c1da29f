#pragma once
// `fovea bake`: a scanned or modelled mesh file to a game-ready .glb. Reads
// (mesh_reader), cleans (mesh_cleaning), decimates (decimation), orients and
// scales to glTF's y-up metres, computes vertex normals and writes one node.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "tools/assets/mesh_cleaning.hpp"

namespace fovea::assets {

enum class UpAxis { y, z };

struct BakeOptions {
  std::filesystem::path input;
  std::filesystem::path output;
  std::optional<std::size_t> targetTriangles;  // none: no decimation
  UpAxis up = UpAxis::y;                       // the input's up axis; the output is y-up
  double scale = 1.0;                          // input units to metres
  // The guard against collapses that turn a face by more than this; 60 degrees
  // keeps folds out yet lets a 870k-triangle scan reach 100k.
  double maxNormalDeviationDeg = 60.0;
};

struct BakeReport {
  CleaningReport cleaning;
  std::size_t trianglesBeforeDecimation = 0;
  std::size_t trianglesOut = 0;
  std::size_t verticesOut = 0;
  glm::dvec3 boundsMin{0.0};  // of the output, metres, y up
  glm::dvec3 boundsMax{0.0};
  double readSec = 0.0, cleanSec = 0.0, decimateSec = 0.0, writeSec = 0.0, totalSec = 0.0;
};

core::Result<BakeReport> bakeMeshFile(const BakeOptions& options);

// Several lines for the terminal: counts, bounding box, times.
std::string describeBake(const BakeOptions& options, const BakeReport& report);

}  // namespace fovea::assets
