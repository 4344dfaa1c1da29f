# Temporal accumulation of AO (passes/ao_temporal.hpp) against its CPU
# reference on synthetic G-buffers (the scenes come from the SSAO tests).
fovea_add_gtest(temporal_gpu_tests LABEL gpu SOURCES
  ao_temporal_test.cpp
  temporal_node_test.cpp
  temporal_culling_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/synthetic_gbuffer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/ssao_test_harness.cpp)
