// One mesh format for `fovea bake`: the whole input is a .ply file.
// PLY: fovea's header parser and its ASCII and binary body readers (ply_header.cpp,
// ply_reader.cpp), then the checks and cleaning every mesh target shares (mesh_fuzz_check.hpp).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/mesh_fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fovea::fuzz::checkMeshBytes("input.ply", fovea::fuzz::asText(data, size));
}
