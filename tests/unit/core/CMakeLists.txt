fovea_add_gtest(core_tests LABEL unit SOURCES result_test.cpp file_test.cpp median_test.cpp)
