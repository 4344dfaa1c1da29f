fovea_add_gtest(graph_tests LABEL unit SOURCES render_graph_test.cpp history_test.cpp texture_desc_test.cpp
  buffer_test.cpp)
