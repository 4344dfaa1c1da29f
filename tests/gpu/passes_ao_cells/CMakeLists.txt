# The AO node's mode space (issue 28, item 4): every cell of estimator x mode
# x rate x temporal runs; the scenes and the CPU comparison come from the
# SSAO tests (one copy of each).
fovea_add_gtest(ao_cells_gpu_tests LABEL gpu SOURCES
  ao_cells_test.cpp
  gtao_rate_grid_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/synthetic_gbuffer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../passes_ssao/ssao_test_harness.cpp)
