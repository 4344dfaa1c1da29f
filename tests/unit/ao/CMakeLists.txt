fovea_add_gtest(ao_tests LABEL unit
  SOURCES ao_choice_test.cpp ssao_kernel_test.cpp view_position_test.cpp)
