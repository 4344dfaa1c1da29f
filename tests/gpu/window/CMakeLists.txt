# The GLFW window context, in a real window under a virtual X server
# (xvfb-run from Debian's xvfb). One ctest entry runs the whole binary.
add_executable(window_tests window_test.cpp)
target_link_libraries(window_tests PRIVATE fovea::engine fovea_warnings GTest::gtest GTest::gtest_main)
target_include_directories(window_tests PRIVATE ${PROJECT_SOURCE_DIR})
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME window_context_under_xvfb
         COMMAND ${XVFB_RUN} --auto-servernum --server-args=-screen\ 0\ 640x480x24
                 $<TARGET_FILE:window_tests>)
# xvfb-run --auto-servernum races when two start at once (both take :99 and
# the first to finish takes the server away): one virtual X server at a time.
set_tests_properties(window_context_under_xvfb PROPERTIES LABELS "gpu;window" TIMEOUT 120
                     RESOURCE_LOCK xvfb)
