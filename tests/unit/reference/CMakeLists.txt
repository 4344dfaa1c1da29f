fovea_add_gtest(reference_tests LABEL unit SOURCES
  octahedral_test.cpp
  converged_ssao_test.cpp
  ssao_ablation_test.cpp)
