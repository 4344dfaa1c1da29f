fovea_add_gtest(gaze_tests LABEL unit SOURCES
  calibration_test.cpp
  device_spec_test.cpp
  filter_test.cpp
  gaze_tracker_test.cpp
  sample_queue_test.cpp
  synthetic_observer_test.cpp
  trace_test.cpp)
fovea_add_gtest(gaze_network_tests LABEL unit SOURCES opengaze_test.cpp pupil_test.cpp
  LIBS cppzmq msgpackc-cxx)
fovea_add_gtest(gaze_fault_tests LABEL unit SOURCES tracker_faults_test.cpp
  LIBS cppzmq msgpackc-cxx)
