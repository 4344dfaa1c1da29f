fovea_add_gtest(deferred_gpu_tests LABEL gpu SOURCES
  deferred_test_scene.cpp
  gbuffer_test.cpp
  lighting_test.cpp
  light_culling_test.cpp
  composite_test.cpp)
# The light-culling test renders the generated cathedral (issue 14).
target_compile_definitions(deferred_gpu_tests PRIVATE
  FOVEA_GENERATED_ASSETS_DIR="${CMAKE_BINARY_DIR}/assets")
add_dependencies(deferred_gpu_tests fovea_assets_generated)
