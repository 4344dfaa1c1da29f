fovea_add_gtest(deferred_passes_tests LABEL unit SOURCES frustum_test.cpp gbuffer_draws_test.cpp)
