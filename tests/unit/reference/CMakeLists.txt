fovea_add_gtest(reference_tests LABEL unit SOURCES
  octahedral_test.cpp
  ssao_kernel_test.cpp
  view_position_test.cpp
  converged_ssao_test.cpp)
