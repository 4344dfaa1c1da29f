// The mesh files `fovea bake` reads, every format through one target:
// readMeshBytes (gzip, the limits, fovea's PLY, OBJ, OFF and STL readers,
// the final index and finiteness checks) and the cleaning that follows
// (mesh_fuzz_check.hpp). mesh_ply, mesh_obj and mesh_stl fuzz one format
// each, with its dictionary.
//
// Input: the first byte picks the file type (its value modulo 5: .ply, .obj,
// .off, .stl, .ply.gz); the rest are the file's bytes.
#include <array>
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/mesh_fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr std::array<const char*, 5> names = {"input.ply", "input.obj", "input.off", "input.stl",
                                                "input.ply.gz"};
  return fovea::fuzz::checkMeshBytes(names[data[0] % names.size()],
                                     fovea::fuzz::asText(data + 1, size - 1));
}
