# Shared main for gpu tests: creates the headless EGL context once and fails
# every test that leaves a GL error in the KHR_debug log.
add_library(fovea_gl_test_main STATIC gl_test_main.cpp)
target_link_libraries(fovea_gl_test_main PUBLIC fovea::engine GTest::gtest PRIVATE fovea_warnings)
target_include_directories(fovea_gl_test_main PUBLIC ${PROJECT_SOURCE_DIR})
