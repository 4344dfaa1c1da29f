fovea_add_gtest(foveation_tests LABEL unit SOURCES gd_csf_test.cpp display_geometry_test.cpp
  fovea_gaze_test.cpp ao_rate_tiles_test.cpp)
