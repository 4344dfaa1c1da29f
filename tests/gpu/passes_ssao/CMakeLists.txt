fovea_add_gtest(ssao_gpu_tests LABEL gpu SOURCES
  synthetic_gbuffer.cpp
  ssao_test_harness.cpp
  ssao_reference_match_test.cpp
  ssao_analytic_test.cpp
  bilateral_blur_test.cpp)
