fovea_add_gtest(metrics_tests LABEL unit SOURCES metrics_test.cpp foveated_metrics_test.cpp ao_raytrace_test.cpp heightfield_ao_test.cpp
  fft_test.cpp jnd_test.cpp displayed_luminance_test.cpp jnd_masking_test.cpp)
