fovea_add_gtest(image_tests LABEL unit SOURCES image_file_test.cpp)
