fovea_add_gtest(reference_tests LABEL unit SOURCES
  octahedral_test.cpp
  converged_ssao_test.cpp
  ssao_ablation_test.cpp
  gtao_reference_test.cpp
  # CPU only (no GL): the ray-cast synthetic G-buffers the SSAO tests use.
  ${PROJECT_SOURCE_DIR}/tests/gpu/passes_ssao/synthetic_gbuffer.cpp)
