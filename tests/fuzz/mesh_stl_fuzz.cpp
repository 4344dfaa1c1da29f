// One mesh format for `fovea bake`: the whole input is a .stl file.
// STL: fovea's binary and ASCII reader (stl_reader.cpp), then the checks and cleaning every mesh
// target shares (mesh_fuzz_check.hpp).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/mesh_fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fovea::fuzz::checkMeshBytes("input.stl", fovea::fuzz::asText(data, size));
}
