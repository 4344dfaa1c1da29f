fovea_add_gtest(foveation_gpu_tests LABEL gpu SOURCES sample_count_map_test.cpp foveation_views_test.cpp
                view_fallbacks_test.cpp)
