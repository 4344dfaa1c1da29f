fovea_add_gtest(ao_tests LABEL unit SOURCES ssao_kernel_test.cpp view_position_test.cpp)
