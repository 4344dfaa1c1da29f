// One mesh format for `fovea bake`: the whole input is a .obj file.
// OBJ: fovea's reader (obj_reader.cpp), then the checks and cleaning every mesh target shares
// (mesh_fuzz_check.hpp).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/mesh_fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fovea::fuzz::checkMeshBytes("input.obj", fovea::fuzz::asText(data, size));
}
