# SSAO on the generated cathedral against the CPU reference (issue 4, item 6).
fovea_add_gtest(cathedral_ao_gpu_tests LABEL gpu SOURCES cathedral_ao_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/ssao_test_harness.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/synthetic_gbuffer.cpp)
target_compile_definitions(cathedral_ao_gpu_tests PRIVATE
  FOVEA_GENERATED_ASSETS_DIR="${CMAKE_BINARY_DIR}/assets")
add_dependencies(cathedral_ao_gpu_tests fovea_assets_generated)
