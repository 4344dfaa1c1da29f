fovea_add_gtest(graph_gpu_tests LABEL gpu SOURCES graph_execute_test.cpp)
