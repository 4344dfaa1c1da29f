fovea_add_gtest(deferred_gpu_tests LABEL gpu SOURCES
  deferred_test_scene.cpp
  gbuffer_test.cpp
  lighting_test.cpp
  composite_test.cpp)
