fovea_add_gtest(gpu_tests LABEL gpu SOURCES
  context_test.cpp
  texture_test.cpp
  readback_test.cpp
  program_test.cpp
  timer_test.cpp
  debug_test.cpp
  live_objects_test.cpp)
