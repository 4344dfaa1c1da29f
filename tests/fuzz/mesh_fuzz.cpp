// The mesh files `fovea bake` reads: fovea's own checks around OpenMesh's
// readers (gzip, header counts, plausibility, indices, finite coordinates)
// and the cleaning that follows. OpenMesh is Debian's prebuilt library, so
// its readers run but are outside the coverage.
//
// Input: the first byte picks the file type (its value modulo 5: .ply, .obj,
// .off, .stl, .ply.gz); the rest are the file's bytes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_check.hpp"
#include "tools/assets/mesh_cleaning.hpp"
#include "tools/assets/mesh_reader.hpp"

using namespace fovea;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr std::array<const char*, 5> names = {"input.ply", "input.obj", "input.off", "input.stl",
                                                "input.ply.gz"};
  const char* name = names[data[0] % names.size()];
  auto soup = assets::readMeshBytes(name, std::string(fuzz::asText(data + 1, size - 1)));
  if (!soup) {
    FUZZ_CHECK(!soup.error().message.empty());
    return 0;
  }
  FUZZ_CHECK(!soup->positions.empty() && !soup->polygons.empty());
  for (const auto& polygon : soup->polygons)
    for (std::uint32_t index : polygon) FUZZ_CHECK(index < soup->positions.size());
  auto cleaned = assets::cleanMesh(*soup, name);
  if (!cleaned) return 0;
  FUZZ_CHECK(cleaned->report.outputTriangles == cleaned->mesh.n_faces());
  FUZZ_CHECK(cleaned->report.outputVertices == cleaned->mesh.n_vertices());
  return 0;
}
