# Multi-rate foveated AO on synthetic G-buffers; the scenes and the CPU
# comparison come from the SSAO tests (one copy of each).
fovea_add_gtest(multirate_gpu_tests LABEL gpu SOURCES
  multirate_ao_test.cpp
  multirate_mode_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/synthetic_gbuffer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/ssao_test_harness.cpp)
