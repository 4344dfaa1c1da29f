fovea_add_gtest(graph_gpu_tests LABEL gpu SOURCES graph_execute_test.cpp history_execute_test.cpp
  buffer_execute_test.cpp)
