fovea_add_gtest(ssao_gpu_tests LABEL gpu SOURCES
  synthetic_gbuffer.cpp
  ssao_test_harness.cpp
  ssao_reference_match_test.cpp
  ssao_analytic_test.cpp
  ssao_frame_rotation_test.cpp
  gtao_test.cpp
  bilateral_blur_test.cpp)

# The blur against the CPU reference on the cathedral and the dragon
# box, captured as the bench captures them (tools/bench), and on small images.
fovea_add_gtest(blur_reference_gpu_tests LABEL gpu SOURCES
  bilateral_blur_reference_test.cpp
  synthetic_gbuffer.cpp
  ssao_test_harness.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/gbuffer_capture.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/camera_choice.cpp
  ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)
target_compile_definitions(blur_reference_gpu_tests PRIVATE FOVEA_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(blur_reference_gpu_tests fovea_assets_generated)
