fovea_add_gtest(render_tests LABEL unit SOURCES frustum_test.cpp draw_list_test.cpp)
