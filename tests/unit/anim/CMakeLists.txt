fovea_add_gtest(anim_tests LABEL unit SOURCES
  camera_path_test.cpp
  camera_pose_test.cpp
  centripetal_spline_test.cpp
  speed_profile_test.cpp)
